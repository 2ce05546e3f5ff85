/**
 * @class pqStockVolumeSettingsWidget
 * @brief The stock "Volume" representation's own settings (Shade, Blend
 * Mode, Isosurfaces, Interpolation Type, cropping, a separate opacity
 * array, the 2-D transfer function, the scattering parameters) in the
 * "Precision Volume" panel, with what the Precision Volume does with them.
 *
 * ParaView 5.11 shows these settings only while the representation is
 * "Volume" (its group's decorator), so a Precision Volume inherits them
 * unseen. Here they are ParaView's own widgets for the same properties
 * (setting one sets the stock Volume's too), above a line that says which
 * of them the Precision Volume does not honour and why, from the
 * representation's information-only property RefusedSettings (the group's
 * one property, function "RefusedSettings"): while any
 * is set nothing is drawn, and the render says so in Output Messages.
 */
#ifndef pqStockVolumeSettingsWidget_h
#define pqStockVolumeSettingsWidget_h

#include "pqPropertyWidget.h"

class QLabel;
class QTimer;
class pqProxyWidget;
class vtkSMPropertyGroup;

class pqStockVolumeSettingsWidget : public pqPropertyWidget
{
  Q_OBJECT
  typedef pqPropertyWidget Superclass;

public:
  pqStockVolumeSettingsWidget(vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent = nullptr);
  ~pqStockVolumeSettingsWidget() override;

  void setView(pqView* view) override;

private Q_SLOTS:
  void scheduleRefresh();
  void refresh();

private:
  QLabel* Status = nullptr;
  pqProxyWidget* Settings = nullptr;
  QTimer* RefreshTimer = nullptr;
};

#endif
