#include "pqStockVolumeSettingsWidget.h"

#include "pqCoreUtilities.h"
#include "pqProxyWidget.h"
#include "vtkCommand.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyGroup.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QLabel>
#include <QStringList>
#include <QTimer>
#include <QVBoxLayout>

namespace
{
// The stock Volume's settings of ParaView 5.11's "Volume Rendering" and
// "Cropping Parameters" groups that change its image, as the
// representation names them (VolumeRenderingMode, which picks the stock
// Volume's mapper, and the transfer functions, edited in the colour-map
// editor, are not among them). Listed properties the proxy lacks are
// skipped by pqProxyWidget.
const QStringList StockSettings = { "Shade", "BlendMode", "IsosurfaceValues", "SliceFunction",
  "InterpolationType", "ScalarOpacityUnitDistance", "UseCropping", "CroppingOrigin",
  "CroppingScale", "UseSeparateOpacityArray", "OpacityArrayName", "OpacityComponent",
  "UseTransfer2D", "UseGradientForTransfer2D", "ColorArray2Name", "GlobalIlluminationReach",
  "VolumetricScatteringBlending", "VolumeAnisotropy" };
} // namespace

pqStockVolumeSettingsWidget::pqStockVolumeSettingsWidget(
  vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent)
  : Superclass(proxy, parent)
{
  // A group widget, not the information-only property's own widget, which
  // pqProxyWidget would disable with the settings inside it.
  this->setProperty(group->GetProperty("RefusedSettings"));
  this->setShowLabel(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  this->Status = new QLabel(this);
  this->Status->setObjectName("RefusedSettingsText");
  this->Status->setWordWrap(true);
  this->Status->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(this->Status);

  // ParaView's own widgets of the (root) representation's properties: the
  // values are the stock Volume's, shared with the Precision Volume.
  this->Settings = new pqProxyWidget(proxy, StockSettings, /*showHeadersFooters=*/false, this);
  this->Settings->setObjectName("StockVolumeSettings");
  this->Settings->setApplyChangesImmediately(true);
  // All of them, advanced ones too (Shade is advanced in ParaView's panel
  // except for "Volume"): they are few, and each decides what is drawn.
  this->Settings->filterWidgets(true);
  layout->addWidget(this->Settings);
  // A change is applied by the inner panel; the outer one renders the view.
  this->connect(this->Settings, SIGNAL(changeFinished()), SIGNAL(changeFinished()));

  this->RefreshTimer = new QTimer(this);
  this->RefreshTimer->setSingleShot(true);
  this->RefreshTimer->setInterval(0);
  this->connect(this->RefreshTimer, SIGNAL(timeout()), SLOT(refresh()));
  pqCoreUtilities::connect(proxy, vtkCommand::UpdatePropertyEvent, this, SLOT(scheduleRefresh()));
  this->scheduleRefresh();
}

pqStockVolumeSettingsWidget::~pqStockVolumeSettingsWidget() = default;

void pqStockVolumeSettingsWidget::setView(pqView* view)
{
  this->Superclass::setView(view);
  this->Settings->setView(view);
}

void pqStockVolumeSettingsWidget::scheduleRefresh()
{
  this->RefreshTimer->start();
}

void pqStockVolumeSettingsWidget::refresh()
{
  vtkSMProxy* proxy = this->proxy();
  vtkSMProperty* property = this->property();
  if (!proxy || !property)
  {
    return;
  }
  proxy->UpdatePropertyInformation(property);
  const QString refused = QString::fromUtf8(vtkSMPropertyHelper(property).GetAsString(0));
  if (refused.isEmpty())
  {
    this->Status->setStyleSheet(QString());
    this->Status->setText(tr("Honoured at these values (Interpolation Type Cubic is VTK 9.2's Linear). "
                             "Refused when set, since not computed yet (nothing is drawn, and this line "
                             "says why): the Slice blend mode, a separate opacity array, 2-D transfer "
                             "functions, volumetric scattering; with a renderer profile also Shade and "
                             "cropping, with the vtk-fixed-point one Isosurface blending."));
    return;
  }
  QStringList lines;
  for (const QString& line : refused.split('\n', Qt::SkipEmptyParts))
  {
    lines << line.toHtmlEscaped();
  }
  this->Status->setStyleSheet("QLabel { color: #b00000; }");
  this->Status->setText(tr("<b>Not drawn</b>: the Precision Volume does not honour<br>%1<br>"
                           "An image without them would be another scene's; see Output Messages.")
                          .arg(lines.join("<br>")));
}
