/**
 * @class pqPrecisionFitJob
 * @brief Fit: an instance model of the model form in use fitted to the
 * scene (about 10-12 renders of 32 x 32, one a converged reference in
 * MPFR), through the render cache (vtkSNRLandscape::DefaultCacheDirectory:
 * the CLI's and the landscape's folder). With the built-in server it runs
 * on a worker thread of vtkPrecisionAdvisor; with a remote one where the
 * data is (a vtkPrecisionRemoteFit proxy, polled); either way the model
 * is installed into the advisor for the scene it was fitted to.
 */
#ifndef pqPrecisionFitJob_h
#define pqPrecisionFitJob_h

#include "pqPrecisionAdvisorScene.h"
#include "pqPrecisionJob.h"

#include "vtkSmartPointer.h"

class vtkPrecisionAdvisor;
class vtkSMSourceProxy;

class pqPrecisionFitJob : public pqPrecisionJob
{
  Q_OBJECT
public:
  pqPrecisionFitJob(vtkPrecisionAdvisor* advisor, const pqPrecisionAdvisorScene& scene, QObject* parent = nullptr);
  ~pqPrecisionFitJob() override;

  QString name() const override { return tr("Fit"); }
  QString start() override;
  States poll() override;
  void cancel() override;
  QString progress() const override;
  QString outcome() const override { return this->Outcome; }
  /** Images rendered or found in the cache so far. */
  int points() const { return this->Points; }
  bool remote() const { return this->RemoteFit != nullptr || this->Remote; }

private:
  States pollRemote();
  vtkPrecisionAdvisor* Advisor;
  pqPrecisionAdvisorScene Scene;
  vtkSmartPointer<vtkSMSourceProxy> RemoteFit;
  bool Remote = false;
  bool Cancelled = false;
  int Points = 0;
  QString Outcome;
};

#endif
