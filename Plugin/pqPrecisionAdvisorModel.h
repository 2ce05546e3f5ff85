/**
 * @class pqPrecisionAdvisorModel
 * @brief The advisor dock's model: the scene of the active representation
 * (pqPrecisionAdvisorScene), the error model that advises on it
 * (vtkPrecisionAdvisor: the fits per data set and form, the loaded model,
 * the descriptor mean model of the scene), the target and uncertainty, and
 * the results made for a scene: the last comparison and the last audit of
 * each data set.
 *
 * One staleness rule for every result: a result belongs to the scene it
 * was made for (its key, pqPrecisionAdvisorScene::FitKey, ComparisonKey,
 * AuditKey). While the scene is that one it is current; after a change it
 * is stale, with what changed; with another data set active it is not
 * shown at all; with nothing loaded nothing is. A fit that is stale is not
 * used (the mean model advises); Edit > Reset Session and a deleted source
 * drop their results.
 *
 * The descriptors of the scene (for the descriptor mean model) are
 * computed where the data is, on a worker thread (a SceneDescriptors
 * helper proxy), after the scene's data, array or transfer function
 * changed; until they are in, the form's constant mean model advises.
 * changed() after every change of the scene, the model or a result.
 */
#ifndef pqPrecisionAdvisorModel_h
#define pqPrecisionAdvisorModel_h

#include "pqPrecisionAdvisorScene.h"
#include "pqReferenceComparison.h"

#include "vtkSmartPointer.h"

#include <QJsonObject>
#include <QMap>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include "pqDataRepresentation.h" // QPointer members need the whole type
#include "pqPipelineSource.h"
class vtkEventQtSlotConnect;
class vtkPrecisionAdvisor;
class vtkPrecisionErrorModel;
class vtkObject;
class vtkSMProxy;
class vtkSMSourceProxy;

class pqPrecisionAdvisorModel : public QObject
{
  Q_OBJECT
public:
  explicit pqPrecisionAdvisorModel(QObject* parent = nullptr);
  ~pqPrecisionAdvisorModel() override;

  void setRepresentation(pqDataRepresentation* repr);
  const pqPrecisionAdvisorScene& scene() const { return this->Scene; }
  vtkPrecisionAdvisor* advisor() const { return this->Advisor; }
  /** The model that advises now (its ray length the scene's). */
  vtkPrecisionErrorModel* model() const;

  ///@{
  /** The advice's target SNR and the uncertainty taken off every prediction (dB). */
  double target() const { return this->Target; }
  double uncertainty() const { return this->Uncertainty; }
  void setTarget(double db);
  void setUncertainty(double db);
  ///@}

  ///@{
  /** "octave" or "paper" (vtkPrecisionAdvisor::SetModelForm). */
  QString modelForm() const;
  bool setModelForm(const QString& form);
  void useMeanModel();
  bool loadModel(const QString& path, QString* error);
  /** Where the scene's descriptors stand: "", "computing", "known" or why they failed. */
  QString descriptorsState() const { return this->DescriptorsState; }
  ///@}

  /** A comparison of a scene: its key, pipeline object and numbers. */
  struct Comparison
  {
    QString Key, DataName, Text;
    QPointer<pqPipelineSource> Source;
    pqReferenceComparisonNumbers Numbers;
    bool HasNumbers = false;
  };
  void setComparison(const pqPrecisionAdvisorScene& scene, pqPipelineSource* source, const QString& text);
  /** The last comparison of the current data set (null: none), and what changed since (""). */
  const Comparison* comparison(QString* stale) const;

  /** An audit of a scene: its record or its failure. */
  struct Audit
  {
    QString Key, Text, Folder;
    QJsonObject Record;
    bool Failed = false;
  };
  void setAudit(const pqPrecisionAdvisorScene& scene, int longestSide, const QJsonObject& record,
    const QString& text, const QString& folder, bool failed);
  /** The last audit of the current data set (null: none), and what changed since (""). */
  const Audit* audit(int longestSide, QString* stale) const;

Q_SIGNALS:
  void changed();

public Q_SLOTS:
  /** Reads the scene again (and soon: many changes come at once). */
  void refreshSoon();

private Q_SLOTS:
  void refresh();
  void propertyModified(vtkObject* caller, unsigned long event, void* client, void* name);
  void forgetSource(pqPipelineSource* source);
  void forgetAll();
  void pollDescriptors();
  void requestDescriptors();

private:
  void linkProxies();
  vtkPrecisionAdvisor* Advisor;
  vtkEventQtSlotConnect* Links;
  QPointer<pqDataRepresentation> Representation;
  QPointer<pqPipelineSource> Source;
  vtkSMProxy* Linked[4] = { nullptr, nullptr, nullptr, nullptr };
  pqPrecisionAdvisorScene Scene;
  double Target = 40.0, Uncertainty = 10.0;
  int LastState = -1;
  QTimer Soon;
  // The descriptors: the helper where the data is, the key they are for.
  vtkSmartPointer<vtkSMSourceProxy> Descriptors;
  QString DescriptorsKey, DescriptorsWanted, DescriptorsState;
  QTimer DescriptorsDelay, DescriptorsPoll;
  QMap<QString, Comparison> Comparisons; // by data identity
  QMap<QString, Audit> Audits;           // by data identity
};

#endif
