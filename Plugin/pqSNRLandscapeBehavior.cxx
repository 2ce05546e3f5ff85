#include "pqSNRLandscapeBehavior.h"
#include "pqTestProbe.h"
#include "pqReferenceComparison.h"

#include "pqLandscapeAbortGate.h"
#include "pqPrecisionTransferFunction.h"

#include "pqActiveObjects.h"
#include "pqPrecisionAdvisorScene.h"
#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqProxy.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "pqObjectBuilder.h"
#include "pqServer.h"
#include "pqMultiViewWidget.h"
#include "pqTabbedMultiViewWidget.h"
#include "vtkNew.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMInputProperty.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMRepresentationProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMViewLayoutProxy.h"
#include "vtkSmartPointer.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionProxy.h"

#include <QAbstractButton>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPointer>
#include <QTabWidget>
#include <QTimer>
#include <QWidget>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>
#include <cstdlib>
#include <cstring>

pqSNRLandscapeBehavior::pqSNRLandscapeBehavior(QObject* parent)
  : QObject(parent)
{
}

pqSNRLandscapeBehavior::~pqSNRLandscapeBehavior() = default;

namespace
{
void FrameHeatMap(pqPipelineSource* landscape, pqView* view);
}

void pqSNRLandscapeBehavior::onStartup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::sourceAdded, this, &pqSNRLandscapeBehavior::onSourceAdded);
  QObject::connect(
    model, &pqServerManagerModel::representationAdded, this, &pqSNRLandscapeBehavior::onRepresentationAdded);
  if (pqTestProbe* probe = pqTestProbe::instance())
  {
    // What the landscape GUI test clicks: ParaView's Apply, the status
    // bar's abort button, the plan line and the p range's field.
    probe->watchWidgets({ "Accept", "AbortButton", "LandscapePlanText", "PrecisionRange" });
  }
}

void pqSNRLandscapeBehavior::onShutdown() {}

void pqSNRLandscapeBehavior::onSourceAdded(pqPipelineSource* source)
{
  if (source && std::strcmp(source->getProxy()->GetXMLName(), pqReferenceComparisonXMLName) == 0)
  {
    this->onComparisonAdded(source);
    return;
  }
  if (!source || std::strcmp(source->getProxy()->GetXMLName(), "SNRLandscape") != 0)
  {
    return;
  }
  if (!pqApplicationCore::instance()->isLoadingState())
  {
    TakeInputTransferFunction(source);
  }
  QObject::connect(source, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this,
    &pqSNRLandscapeBehavior::onLandscapeUpdated);
  this->watchForAbort(source);
  if (!pqApplicationCore::instance()->isLoadingState())
  {
    // Its first push of properties is its first Apply: ParaView then shows
    // the outputs in the active view, and the heat map's is to be a view of
    // its own.
    QPointer<pqPipelineSource> landscape = source;
    vtkNew<vtkCallbackCommand> observer;
    observer->SetClientData(new FirstApply{ this, landscape });
    observer->SetClientDataDeleteCallback([](void* data) { delete static_cast<FirstApply*>(data); });
    observer->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
      auto* first = static_cast<FirstApply*>(data);
      if (first->Landscape && first->Landscape->modifiedState() == pqProxy::UNINITIALIZED)
      {
        first->Behavior->prepareHeatMapView(first->Landscape);
      }
    });
    source->getProxy()->AddObserver(vtkCommand::UpdateEvent, observer);
  }
}

void pqSNRLandscapeBehavior::prepareHeatMapView(pqPipelineSource* landscape)
{
  if (this->HeatMapViews.value(landscape) || !landscape->getOutputPort(0)->getRepresentations(nullptr).isEmpty())
  {
    return;
  }
  // The heat map's view, active while ParaView shows the outputs
  // (pqApplyBehavior shows them in the active view and puts a new one into
  // the active view's layout: the heat map and its contours go there, the
  // curves to a chart beside it by the filter's hints). Its tab is the one
  // shown after the Apply; the volume's tab is a click away, unchanged.
  pqView* heat = this->heatMapView(landscape, landscape->getServer());
  pqActiveObjects::instance().setActiveView(heat);
  auto* tabs = qobject_cast<pqTabbedMultiViewWidget*>(pqApplicationCore::instance()->manager("MULTIVIEW_WIDGET"));
  vtkSMViewLayoutProxy* layout = vtkSMViewLayoutProxy::FindLayout(heat->getViewProxy());
  if (tabs && layout)
  {
    QTabWidget* tabWidget = tabs->findChild<QTabWidget*>();
    if (QWidget* tab = tabs->findTab(layout))
    {
      if (tabWidget && tabWidget->indexOf(tab) >= 0)
      {
        tabs->setCurrentTab(tabWidget->indexOf(tab));
      }
    }
  }
}

void pqSNRLandscapeBehavior::onComparisonAdded(pqPipelineSource* comparison)
{
  // Made from the Filters menu (the dock's Compare configures its own before
  // registering it): the scene
  // of the input's Precision Volume in the active view, else at least the
  // input's transfer function.
  if (!pqApplicationCore::instance()->isLoadingState() &&
    !comparison->getProxy()->HasAnnotation(pqReferenceComparisonConfiguredAnnotation))
  {
    vtkSMProxy* proxy = comparison->getProxy();
    auto* input = vtkSMInputProperty::SafeDownCast(proxy->GetProperty("Input"));
    vtkSMProxy* inputProxy = input && input->GetNumberOfProxies() > 0 ? input->GetProxy(0) : nullptr;
    pqPipelineSource* upstream =
      pqApplicationCore::instance()->getServerManagerModel()->findItem<pqPipelineSource*>(inputProxy);
    pqOutputPort* port = upstream
      ? upstream->getOutputPort(static_cast<int>(input->GetOutputPortForConnection(0)))
      : nullptr;
    pqDataRepresentation* shown = port ? port->getRepresentation(pqActiveObjects::instance().activeView()) : nullptr;
    if (!pqConfigureReferenceComparison(proxy, shown).isEmpty())
    {
      const QString json = pqPrecisionTransferFunctionOf(port);
      if (!json.isEmpty())
      {
        vtkSMPropertyHelper(proxy, "TransferFunctionJSON").Set(json.toUtf8().constData());
      }
    }
  }
  QObject::connect(comparison, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this,
    [](pqPipelineSource* updated) {
      for (pqDataRepresentation* shown : updated->getOutputPort(0)->getRepresentations(nullptr))
      {
        pqLabelReferenceComparison(shown, false);
      }
    });
  this->watchForAbort(comparison);
}

void pqSNRLandscapeBehavior::watchForAbort(pqPipelineSource* source)
{
  // The abort button, for runs in this process (builtin session).
  if (auto* local = vtkAlgorithm::SafeDownCast(source->getProxy()->GetClientSideObject()))
  {
    if (!this->AbortGate)
    {
      this->AbortGate = new pqLandscapeAbortGate(this);
    }
    this->AbortGate->watch(local);
  }
}

namespace
{
// The curves' p axis over the landscape's p range, not the chart's rounded
// one (2..32 ran to 40). ParaView turns a chart's custom range off when an
// Apply resets its view: set again after every run.
void SetChartRange(vtkSMProxy* landscape, vtkSMProxy* chart)
{
  if (!chart->GetProperty("BottomAxisUseCustomRange") || !landscape->GetProperty("PrecisionRange"))
  {
    return;
  }
  vtkSMPropertyHelper range(landscape, "PrecisionRange");
  vtkSMPropertyHelper(chart, "BottomAxisUseCustomRange").Set(1);
  vtkSMPropertyHelper(chart, "BottomAxisRangeMinimum").Set(range.GetAsDouble(0));
  vtkSMPropertyHelper(chart, "BottomAxisRangeMaximum").Set(range.GetAsDouble(1));
  chart->UpdateVTKObjects();
}

} // namespace

void pqSNRLandscapeBehavior::onLandscapeUpdated(pqPipelineSource* source)
{
  // After an abort nothing changed, so Apply would stay greyed: a new run
  // token lights it, and Apply then goes on where the run stopped. Set from
  // the event loop, once the Apply that ran the landscape has returned: the
  // properties panel marks its proxies unmodified when it is done, which
  // would grey Apply again.
  QPointer<pqPipelineSource> later = source;
  QTimer::singleShot(0, this, [later]() {
    if (!later)
    {
      return;
    }
    // The heat map framed again and the curves' chart kept on the
    // landscape's p range after this Apply's reset of their views.
    if (pqOutputPort* heat = later->getOutputPort(0))
    {
      for (pqDataRepresentation* shown : heat->getRepresentations(nullptr))
      {
        FrameHeatMap(later, shown->getView());
      }
    }
    if (pqOutputPort* curves = later->getOutputPort(3))
    {
      for (pqDataRepresentation* shown : curves->getRepresentations(nullptr))
      {
        if (shown->getView() && shown->getView()->getProxy()->GetProperty("BottomAxisUseCustomRange"))
        {
          SetChartRange(later->getProxy(), shown->getView()->getProxy());
          shown->renderViewEventually();
        }
      }
    }
    if (later->modifiedState() != pqProxy::UNMODIFIED)
    {
      return;
    }
    vtkSMProxy* proxy = later->getProxy();
    proxy->UpdatePropertyInformation(proxy->GetProperty("LastError"));
    const char* error = vtkSMPropertyHelper(proxy, "LastError").GetAsString();
    if (error && std::strncmp(error, "landscape aborted after", 23) == 0)
    {
      vtkSMPropertyHelper(proxy, "RunToken").Set(vtkSMPropertyHelper(proxy, "RunToken").GetAsInt() + 1);
      // A property without a widget does not mark its proxy modified.
      later->setModifiedState(pqProxy::MODIFIED);
    }
  });
}

bool pqSNRLandscapeBehavior::TakeInputTransferFunction(pqPipelineSource* landscape)
{
  vtkSMProxy* proxy = landscape ? landscape->getProxy() : nullptr;
  if (!proxy || std::strcmp(proxy->GetXMLName(), "SNRLandscape") != 0 ||
    !proxy->GetProperty("TransferFunctionJSON") ||
    std::strlen(vtkSMPropertyHelper(proxy, "TransferFunctionJSON").GetAsString()) != 0)
  {
    return false;
  }
  auto* input = vtkSMInputProperty::SafeDownCast(proxy->GetProperty("Input"));
  vtkSMProxy* inputProxy = input && input->GetNumberOfProxies() > 0 ? input->GetProxy(0) : nullptr;
  pqPipelineSource* upstream =
    pqApplicationCore::instance()->getServerManagerModel()->findItem<pqPipelineSource*>(inputProxy);
  pqOutputPort* port = upstream ? upstream->getOutputPort(static_cast<int>(input->GetOutputPortForConnection(0)))
                                : nullptr;
  const QString json = pqPrecisionTransferFunctionOf(port);
  if (json.isEmpty())
  {
    return false;
  }
  vtkSMPropertyHelper(proxy, "TransferFunctionJSON").Set(json.toUtf8().constData());
  vtkSMPropertyHelper(proxy, "NormalizedTransferFunction").Set(0);
  // And the lighting, blend mode, interpolation and region of the input's
  // volume in the active view, as it draws them.
  const pqPrecisionAdvisorScene scene =
    pqPrecisionAdvisorScene::Of(port->getRepresentation(pqActiveObjects::instance().activeView()));
  if (scene.IsVolume())
  {
    scene.SetSceneProperties(proxy);
  }
  return true;
}

namespace
{
void SetIfPresent(vtkSMProxy* proxy, const char* name, const char* value)
{
  if (proxy->GetProperty(name))
  {
    vtkSMPropertyHelper(proxy, name).Set(value);
  }
}

void SetIfPresent(vtkSMProxy* proxy, const char* name, int value)
{
  if (proxy->GetProperty(name))
  {
    vtkSMPropertyHelper(proxy, name).Set(value);
  }
}
}

void pqSNRLandscapeBehavior::onRepresentationAdded(pqRepresentation* repr)
{
  // After ParaView has given the new representation its own defaults (the
  // chart's series visibility among them).
  QPointer<pqDataRepresentation> later = qobject_cast<pqDataRepresentation*>(repr);
  QTimer::singleShot(0, this, [this, later]() {
    if (later)
    {
      this->labelLandscapeOutput(later);
    }
  });
}

// The heat map's view of a landscape: a render view of its own (the
// volume's 3-D view has the volume's camera, and a heat map drawn there was
// a strip off its edge), made once per landscape in a layout tab of its own
// (split into the volume's tab it halved the volume's view); the curves'
// chart, made while it is active, joins it there.
pqView* pqSNRLandscapeBehavior::heatMapView(pqPipelineSource* landscape, pqServer* server)
{
  QPointer<pqView>& view = this->HeatMapViews[landscape];
  if (!view)
  {
    vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
    vtkSmartPointer<vtkSMProxy> layout;
    layout.TakeReference(server->proxyManager()->NewProxy("misc", "ViewLayout"));
    auto* tab = vtkSMViewLayoutProxy::SafeDownCast(layout);
    if (tab)
    {
      controller->InitializeProxy(tab);
      const QString name = QString("%1 (landscape)").arg(landscape->getSMName());
      controller->RegisterLayoutProxy(tab, name.toUtf8().constData());
    }
    pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
    view = builder->createView("RenderView", server);
    // Split before the chart comes (it takes the empty cell): side by side
    // only in a very wide area, else the heat map above the curves, both
    // as wide as the area (side by side in a squarish one, both were narrow
    // strips).
    QWidget* area = pqApplicationCore::instance()->manager("MULTIVIEW_WIDGET")
      ? qobject_cast<QWidget*>(pqApplicationCore::instance()->manager("MULTIVIEW_WIDGET"))
      : nullptr;
    const bool wide = area && area->width() > 1.6 * area->height();
    if (tab)
    {
      const int first = wide ? tab->SplitHorizontal(0, 0.5) : tab->SplitVertical(0, 0.55);
      tab->AssignView(first, view->getViewProxy());
    }
    controller->AssignViewToLayout(view->getViewProxy(), tab, 0);
    SetIfPresent(view->getProxy(), "OrientationAxesVisibility", 0);
  }
  return view;
}

namespace
{
// Where the heat map goes in its view, in shares of the view's width and
// height: room in pixels for the axes' labels and titles left of and below
// it and for the colour legend at the right, whatever the view's size.
struct ImageArea
{
  double Left, Right, Bottom, Top;
  ImageArea(int width, int height)
    : Left(std::min(0.3, 95.0 / width))
    , Right(std::max(0.6, 1.0 - 110.0 / width))
    , Bottom(std::min(0.3, 55.0 / height))
    , Top(std::max(0.7, 1.0 - 20.0 / height))
  {
  }
};

// The landscape's representations (heat map, contours) in one view.
std::vector<pqDataRepresentation*> ShownIn(pqPipelineSource* landscape, pqView* view)
{
  std::vector<pqDataRepresentation*> shown;
  for (int port : { 0, 4 })
  {
    if (pqOutputPort* output = landscape->getOutputPort(port))
    {
      if (pqDataRepresentation* r = output->getRepresentation(view))
      {
        shown.push_back(r);
      }
    }
  }
  return shown;
}

// Frames the heat map in its view: the whole image in the share of the view
// above, the s (or q) axis stretched so that the image has that share's
// shape (a p x s landscape spans 30 bits and a few rates: drawn as it is,
// it was a thin strip), the grid labelling the data's values all the same.
// With the view's size on the screen, so after the view is laid out, and
// again after each run (an Apply resets the camera).
void FrameHeatMap(pqPipelineSource* landscape, pqView* view)
{
  pqOutputPort* heat = landscape ? landscape->getOutputPort(0) : nullptr;
  vtkPVDataInformation* info = heat ? heat->getDataInformation() : nullptr;
  QWidget* widget = view ? view->widget() : nullptr;
  if (!info || !widget || widget->width() < 2 || widget->height() < 2 || !heat->getRepresentation(view))
  {
    return;
  }
  double b[6];
  info->GetBounds(b);
  const double across = b[1] - b[0], along = b[3] - b[2];
  if (!(across > 0) || !(along > 0))
  {
    return;
  }
  const ImageArea area(widget->width(), widget->height());
  const double width = (area.Right - area.Left) * widget->width();
  const double height = (area.Top - area.Bottom) * widget->height();
  const double stretch = std::min(100.0, std::max(0.25, across * height / (along * width)));
  const double scale[3] = { 1.0, stretch, 1.0 };
  for (pqDataRepresentation* r : ShownIn(landscape, view))
  {
    vtkSMProxy* proxy = r->getProxy();
    if (proxy->GetProperty("Scale"))
    {
      vtkSMPropertyHelper(proxy, "Scale").Set(scale, 3);
    }
    proxy->UpdateVTKObjects();
  }
  vtkSMProxy* v = view->getProxy();
  if (vtkSMProxy* grid = v->GetProperty("AxesGrid") ? vtkSMPropertyHelper(v, "AxesGrid", true).GetAsProxy() : nullptr)
  {
    // The view's grid (a representation's has no DataScale): labels in p
    // and s, not in the stretched units.
    vtkSMPropertyHelper(grid, "DataScale").Set(scale, 3);
    // Around the image alone (the view's bounds reached down to s = 0).
    const double around[6] = { b[0], b[1], b[2] * stretch, b[3] * stretch, b[4], b[5] };
    vtkSMPropertyHelper(grid, "UseCustomBounds").Set(1);
    vtkSMPropertyHelper(grid, "CustomBounds").Set(around, 6);
    // p labelled at round steps: left to itself the grid labelled a narrow
    // view's p axis once.
    const double step = across > 40 ? 20 : across > 20 ? 10 : across > 8 ? 5 : 1;
    std::vector<double> labels;
    for (double at = std::ceil(b[0] / step) * step; at <= b[1]; at += step)
    {
      labels.push_back(at);
    }
    vtkSMPropertyHelper(grid, "XAxisUseCustomLabels").Set(1);
    vtkSMPropertyHelper(grid, "XAxisLabels").Set(labels.data(), static_cast<unsigned int>(labels.size()));
    grid->UpdateVTKObjects();
  }
  const double aspect = static_cast<double>(widget->width()) / widget->height();
  const double w = across, h = along * stretch;
  const double parallelScale = std::max(h / (2.0 * (area.Top - area.Bottom)), w / (2.0 * (area.Right - area.Left) * aspect));
  // The image's centre at the centre of its share of the view.
  const double dx = (0.5 - 0.5 * (area.Left + area.Right)) * 2.0 * parallelScale * aspect;
  const double dy = (0.5 - 0.5 * (area.Bottom + area.Top)) * 2.0 * parallelScale;
  const double focal[3] = { 0.5 * (b[0] + b[1]) + dx, 0.5 * (b[2] + b[3]) * stretch + dy, 0.0 };
  const double position[3] = { focal[0], focal[1], 10.0 * std::max(w, h) };
  vtkSMProxy* lut = vtkSMPropertyHelper(heat->getRepresentation(view)->getProxy(), "LookupTable", true).GetAsProxy();
  if (vtkSMProxy* bar = lut ? vtkSMTransferFunctionProxy::FindScalarBarRepresentation(lut, v) : nullptr)
  {
    const double at[2] = { area.Right + 12.0 / widget->width(), area.Bottom };
    vtkSMPropertyHelper(bar, "Position").Set(at, 2);
    vtkSMPropertyHelper(bar, "ScalarBarLength").Set(area.Top - area.Bottom - 30.0 / widget->height());
    bar->UpdateVTKObjects();
  }
  const double up[3] = { 0.0, 1.0, 0.0 };
  vtkSMPropertyHelper(v, "CameraParallelProjection").Set(1);
  vtkSMPropertyHelper(v, "CameraFocalPoint").Set(focal, 3);
  vtkSMPropertyHelper(v, "CameraPosition").Set(position, 3);
  vtkSMPropertyHelper(v, "CameraViewUp").Set(up, 3);
  vtkSMPropertyHelper(v, "CameraParallelScale").Set(parallelScale);
  v->UpdateVTKObjects();
  view->render();
}
} // namespace

void pqSNRLandscapeBehavior::labelLandscapeOutput(pqDataRepresentation* data)
{
  pqOutputPort* port = data ? data->getOutputPortFromInput() : nullptr;
  vtkSMProxy* producer = port && port->getSource() ? port->getSource()->getProxy() : nullptr;
  if (producer && std::strcmp(producer->GetXMLName(), pqReferenceComparisonXMLName) == 0)
  {
    pqLabelReferenceComparison(data, true);
    return;
  }
  if (!producer || std::strcmp(producer->GetXMLName(), "SNRLandscape") != 0 || !data->getView())
  {
    return;
  }
  const int number = port->getPortNumber();
  vtkSMProxy* proxy = data->getProxy();
  vtkSMProxy* view = data->getView()->getProxy();
  const int kind = vtkSMPropertyHelper(producer, "SweepKind").GetAsInt();
  vtkPVDataInformation* info = port->getDataInformation();
  switch (number)
  {
    case 0: // the heat map: SNR_dB over p and s (or q), 2-D, labelled axes
      vtkSMPVRepresentationProxy::SetScalarColoring(proxy, "SNR_dB", vtkDataObject::POINT);
      if (vtkSMProxy* lut = vtkSMPropertyHelper(proxy, "LookupTable", true).GetAsProxy())
      {
        vtkSMTransferFunctionProxy::ApplyPreset(lut, "Viridis (matplotlib)", true);
        vtkSMPVRepresentationProxy::SetScalarBarVisibility(proxy, view, true);
        if (vtkSMProxy* bar = vtkSMTransferFunctionProxy::FindScalarBarRepresentation(lut, view))
        {
          // Upright at the right edge, beside the image (FrameHeatMap places it).
          vtkSMPropertyHelper(bar, "Title").Set("SNR (dB)");
          vtkSMPropertyHelper(bar, "ComponentTitle").Set("");
          vtkSMPropertyHelper(bar, "AutoOrient").Set(0);
          SetIfPresent(bar, "Orientation", "Vertical");
          SetIfPresent(bar, "WindowLocation", "Any Location");
          vtkSMPropertyHelper(bar, "HorizontalTitle").Set(1);
          bar->UpdateVTKObjects();
        }
      }
      SetIfPresent(view, "InteractionMode", "2D");
      if (vtkSMProxy* grid = view->GetProperty("AxesGrid") ? vtkSMPropertyHelper(view, "AxesGrid", true).GetAsProxy() : nullptr)
      {
        // The view's grid, the heat map's view being its own: axes in p and
        // s (or q), labelled below and left only (both XY faces of a flat
        // image labelled each axis twice).
        vtkSMPropertyHelper(grid, "Visibility").Set(1);
        vtkSMPropertyHelper(grid, "XTitle").Set("p (bits)");
        vtkSMPropertyHelper(grid, "YTitle").Set(kind == 0 ? "q (bits)" : "s (samples\nper voxel)");
        SetIfPresent(grid, "FacesToRender", 4); // Min-XY
        SetIfPresent(grid, "AxesToLabel", 3); // Min-X, Min-Y
        grid->UpdateVTKObjects();
      }
      proxy->UpdateVTKObjects();
      view->UpdateVTKObjects();
      {
        QPointer<pqPipelineSource> landscape = port->getSource();
        QPointer<pqView> later = data->getView();
        QTimer::singleShot(0, [landscape, later]() { FrameHeatMap(landscape, later); });
      }
      break;
    case 4: // the contours over it, in one plain colour
      vtkSMPVRepresentationProxy::SetScalarColoring(proxy, nullptr, vtkDataObject::POINT);
      {
        const double white[3] = { 1, 1, 1 };
        vtkSMPropertyHelper(proxy, "AmbientColor").Set(white, 3);
        vtkSMPropertyHelper(proxy, "DiffuseColor").Set(white, 3);
      }
      SetIfPresent(proxy, "LineWidth", 2);
      {
        // Stretched as the heat map under it.
        QPointer<pqPipelineSource> landscape = port->getSource();
        QPointer<pqView> later = data->getView();
        QTimer::singleShot(0, [landscape, later]() { FrameHeatMap(landscape, later); });
      }
      break;
    case 3: // SNR against p, one line per s (or q)
      SetIfPresent(proxy, "UseIndexForXAxis", 0);
      SetIfPresent(proxy, "XArrayName", "p");
      if (info)
      {
        // Every SNR column a line; p is the axis, not a series.
        vtkPVDataSetAttributesInformation* rows = info->GetRowDataInformation();
        // Each keyed by its s (or q) alone ("SNR_dB s=3" made a key as wide
        // as a third of the chart).
        std::vector<std::string> values, labels;
        for (int i = 0; rows && i < rows->GetNumberOfArrays(); ++i)
        {
          const std::string name = rows->GetArrayInformation(i)->GetName();
          values.push_back(name);
          values.push_back(name == "p" ? "0" : "1");
          const std::string::size_type space = name.rfind(' ');
          if (name != "p" && space != std::string::npos)
          {
            labels.push_back(name);
            labels.push_back(name.substr(space + 1));
          }
        }
        auto setAll = [proxy](const char* property, const std::vector<std::string>& all) {
          if (proxy->GetProperty(property) && !all.empty())
          {
            vtkSMPropertyHelper helper(proxy, property);
            helper.SetNumberOfElements(static_cast<unsigned int>(all.size()));
            for (unsigned int k = 0; k < all.size(); ++k)
            {
              helper.Set(k, all[k].c_str());
            }
          }
        };
        setAll("SeriesVisibility", values);
        setAll("SeriesLabel", labels);
      }
      // A short title at a size the chart's width holds ("SNR against p,
      // one line per s" was cut), the p axis over the landscape's range, not
      // the chart's rounded one, and the key where the curves are not: they
      // rise with p to their plateaus, so low p and high SNR (top left) is empty.
      SetIfPresent(view, "ChartTitle", kind == 0 ? "SNR against p, a line per q" : "SNR against p, a line per s");
      SetIfPresent(view, "ChartTitleFontSize", 12);
      SetIfPresent(view, "BottomAxisTitle", "p (bits)");
      SetIfPresent(view, "LeftAxisTitle", "SNR (dB)");
      SetIfPresent(view, "LegendLocation", 0); // TopLeft
      SetIfPresent(view, "LegendFontSize", 9);
      SetChartRange(producer, view);
      break;
    default:
      return;
  }
  proxy->UpdateVTKObjects();
  view->UpdateVTKObjects();
  data->renderViewEventually();
}
