/**
 * @class pqPrecisionAuditJob
 * @brief Audit this Volume (docs/audit.md) for ParaView's stock "Volume"
 * representation of image data, where the data is: a vtkPrecisionAuditJob
 * proxy on the representation's server (this process with the built-in
 * server), which runs the audit engine vtkPrecisionAudit on a worker
 * thread; polled through its information properties, so the GUI never
 * waits for it.
 *
 * What it takes from the view, without changing anything there: the
 * representation's input with its colour array as the scalars; the colour
 * map and opacity function as colour-map JSON in data units; the camera and
 * the view's aspect at most `longestSide` pixels a side; the mapper
 * (Volume Rendering Mode "Ray Cast Only" is VTK's fixed-point ray caster,
 * "Smart" and "GPU Based" its GPU ray caster, rays jittered as ParaView's
 * representation jitters them), the Scalar Opacity Unit Distance and the
 * still render's sample distance (computed where the data is from its
 * spacing, as vtkSmartVolumeMapper locks it). A scene the audit cannot
 * render as ParaView does is refused with the reason.
 */
#ifndef pqPrecisionAuditJob_h
#define pqPrecisionAuditJob_h

#include "pqPrecisionAdvisorScene.h"
#include "pqPrecisionJob.h"

#include "vtkSmartPointer.h"

#include <QJsonObject>

class vtkSMSourceProxy;

class pqPrecisionAuditJob : public pqPrecisionJob
{
  Q_OBJECT
public:
  pqPrecisionAuditJob(const pqPrecisionAdvisorScene& scene, int longestSide, QObject* parent = nullptr);
  ~pqPrecisionAuditJob() override;

  /** "" when the scene can be audited, else why not (checked before a job is made, too). */
  static QString Check(const pqPrecisionAdvisorScene& scene);

  QString name() const override { return tr("Audit"); }
  QString start() override;
  States poll() override;
  void cancel() override;
  QString progress() const override;
  QString outcome() const override { return this->Outcome; }

  const pqPrecisionAdvisorScene& scene() const { return this->Scene; }
  int longestSide() const { return this->LongestSide; }
  /** audit.json, once done. */
  const QJsonObject& result() const { return this->Result; }
  /** What was audited, in words. */
  const QString& description() const { return this->Description; }
  /** Where its files are (out/ inside). */
  const QString& folder() const { return this->Folder; }

private:
  pqPrecisionAdvisorScene Scene;
  int LongestSide;
  vtkSmartPointer<vtkSMSourceProxy> Proxy;
  bool Cancelled = false;
  QString Message, Outcome, Description, Folder;
  double Seconds = 0.0;
  QJsonObject Result;
};

#endif
