#include "pqLandscapeAbortGate.h"

#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqProgressManager.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"

#include <QApplication>
#include <QEvent>
#include <QToolButton>
#include <QWidget>

namespace
{
bool IsUserInput(QEvent::Type t)
{
  switch (t)
  {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
    case QEvent::ShortcutOverride:
    case QEvent::Shortcut:
    case QEvent::Wheel:
    case QEvent::ContextMenu:
    case QEvent::TouchBegin:
    case QEvent::TouchUpdate:
    case QEvent::TouchEnd:
    case QEvent::DragEnter:
    case QEvent::DragMove:
    case QEvent::Drop:
    case QEvent::TabletPress:
    case QEvent::TabletMove:
    case QEvent::TabletRelease:
      return true;
    default:
      return false;
  }
}

template <void (pqLandscapeAbortGate::*Method)(vtkObject*)>
void Forward(vtkObject* caller, unsigned long, void* clientData, void*)
{
  (static_cast<pqLandscapeAbortGate*>(clientData)->*Method)(caller);
}
}

pqLandscapeAbortGate::pqLandscapeAbortGate(QObject* parent)
  : QObject(parent)
{
  QObject::connect(pqApplicationCore::instance()->getProgressManager(), &pqProgressManager::abort, this,
    &pqLandscapeAbortGate::onAbortPressed);
}

pqLandscapeAbortGate::~pqLandscapeAbortGate() = default;

void pqLandscapeAbortGate::watch(vtkAlgorithm* landscape)
{
  if (!landscape)
  {
    return;
  }
  struct Hook
  {
    unsigned long Event;
    void (*Callback)(vtkObject*, unsigned long, void*, void*);
  };
  for (const Hook& h : { Hook{ vtkCommand::StartEvent, &Forward<&pqLandscapeAbortGate::onStart> },
         Hook{ vtkCommand::ProgressEvent, &Forward<&pqLandscapeAbortGate::onProgress> },
         Hook{ vtkCommand::EndEvent, &Forward<&pqLandscapeAbortGate::onEnd> } })
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(h.Callback);
    command->SetClientData(this);
    landscape->AddObserver(h.Event, command);
  }
}

void pqLandscapeAbortGate::onStart(vtkObject* caller)
{
  this->Running = vtkAlgorithm::SafeDownCast(caller);
  this->SinceEvents.start();
  QWidget* main = pqCoreUtilities::mainWidget();
  this->AbortButton = main ? main->findChild<QToolButton*>("AbortButton") : nullptr;
  pqApplicationCore::instance()->getProgressManager()->setEnableAbort(true);
}

void pqLandscapeAbortGate::onProgress(vtkObject* caller)
{
  if (caller != this->Running || this->InEvents || this->SinceEvents.elapsed() < 100)
  {
    return;
  }
  this->InEvents = true;
  // ParaView's progress manager drops every press during progress that is
  // not addressed to the abort button itself, the press's first stop (the
  // window) included; this gate does the blocking instead, for the window.
  pqProgressManager* progress = pqApplicationCore::instance()->getProgressManager();
  const bool wasUnblocked = progress->unblockEvents(true);
  qApp->installEventFilter(this);
  QApplication::processEvents(QEventLoop::AllEvents, 20);
  qApp->removeEventFilter(this);
  progress->unblockEvents(wasUnblocked);
  this->InEvents = false;
  this->SinceEvents.restart();
}

void pqLandscapeAbortGate::onEnd(vtkObject* caller)
{
  if (caller == this->Running)
  {
    this->Running = nullptr;
    pqApplicationCore::instance()->getProgressManager()->setEnableAbort(false);
  }
}

void pqLandscapeAbortGate::onAbortPressed()
{
  if (this->Running)
  {
    this->Running->SetAbortExecute(1);
  }
}

bool pqLandscapeAbortGate::eventFilter(QObject* receiver, QEvent* event)
{
  if (event->type() == QEvent::Timer)
  {
    // A timer may render a view (the interactor's still render), and a
    // render updates the pipeline the landscape is running in: timers wait
    // (a timer whose event is dropped fires again later), but for the GUI
    // test probe's timer, which only writes what the parts last showed.
    return receiver->objectName() != QLatin1String("pdvrTestProbeTimer");
  }
  if (!IsUserInput(event->type()))
  {
    return false;
  }
  // Qt hands input first to the window (a QWindow), which passes it on to
  // the widget under the pointer or with the focus: judged there.
  auto* widget = qobject_cast<QWidget*>(receiver);
  if (!widget)
  {
    return false;
  }
  const bool toAbort =
    this->AbortButton && (widget == this->AbortButton || this->AbortButton->isAncestorOf(widget));
  return !toAbort; // dropped unless it is for the abort button
}
