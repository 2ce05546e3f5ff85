/**
 * @class pqPrecisionAdvisorScene
 * @brief The scene the advisor dock advises on, as read from the active
 * representation: what data set, array, transfer function, q and camera
 * kind (what a fit depends on), the data's size and the Precision Volume's
 * s, and the settings the Precision Volume refuses.
 *
 * It also gives the keys that tell whether a result still belongs to the
 * scene: a fit's (FitKey: data, array, transfer function, q, camera kind),
 * a comparison's (everything the comparison copied from the view: its
 * numerics and camera too) and an audit's (the stock Volume's mapper,
 * distances, camera and size). A result made for another key is stale.
 */
#ifndef pqPrecisionAdvisorScene_h
#define pqPrecisionAdvisorScene_h

#include <QPointer>
#include <QString>

#include "pqDataRepresentation.h" // QPointer members need the whole type
#include "vtkPrecisionSceneSettings.h"
#include "vtkSmartPointer.h"
class pqOutputPort;
class pqView;
class vtkSMProxy;

class pqPrecisionAdvisorScene
{
public:
  enum Kinds
  {
    NONE,             // nothing active, or no data
    PRECISION_VOLUME, // the "Precision Volume" representation
    STOCK_VOLUME,     // ParaView's "Volume"
    OTHER             // any other representation of the data
  };

  /** The scene of a representation (NONE for null). */
  static pqPrecisionAdvisorScene Of(pqDataRepresentation* repr);

  Kinds Kind = NONE;
  QPointer<pqDataRepresentation> Representation;
  QString Identity; // the source proxy's global id and port: what tells data sets apart
  QString DataName;
  QString Array;
  QString TransferFunction; // ParaView colour-map JSON of the colour map and opacity
  int Quantization = 0;
  bool Parallel = false;
  int Dimensions[3] = { 0, 0, 0 };
  double RayLength = 0.0; // l: the largest dimension
  double SamplesPerVoxel = 2.0;
  // SamplesPerVoxel is the stock Volume's still-frame distance (the
  // representation's Samples Per Voxel is 0), in samples per voxel.
  bool StockSampling = false;
  bool RemoteServer = false;
  /**
   * The settings the precision study (the fit, Compare) refuses for this
   * scene, one a line: those the Precision Volume's ray caster does not
   * compute (vtkPrecisionVolumeMapper::DescribeStudyRefusals). For both
   * volume representations: they share Shade, the blend mode, cropping
   * and the rest.
   */
  QString Refusal;
  /**
   * What the audit refuses (DescribeAuditRefusals): the above and what
   * its exact reference and renderer profiles do not render yet (Shade,
   * the blend modes but Composite, Nearest, cropping, clipping).
   */
  QString AuditRefusal;
  /**
   * The representation's lighting (Shade, its material and the view's
   * switched-on lights, copied), blend mode and iso-values, interpolation
   * and cropping region, as the fit and Compare render them; never null.
   */
  vtkSmartPointer<vtkPrecisionSceneSettings> Settings = vtkSmartPointer<vtkPrecisionSceneSettings>::New();
  /** Sets Settings on a proxy that exposes the SceneSettings properties (the comparison, the remote fit). */
  void SetSceneProperties(vtkSMProxy* proxy) const;

  bool IsVolume() const { return this->Kind == PRECISION_VOLUME || this->Kind == STOCK_VOLUME; }
  pqOutputPort* Port() const;
  pqView* View() const;

  /** What a fit depends on. */
  QString FitKey() const;
  /** What a comparison of this view depends on. */
  QString ComparisonKey() const;
  /** What an audit of this view at at most longestSide pixels depends on. */
  QString AuditKey(int longestSide) const;
  /**
   * What a job's outcome line ("Fit refused: ... Shade", "Audit done")
   * speaks of: the data, its colouring, the representation and the refused
   * settings, not the camera. The line goes when this changes.
   */
  QString OutcomeKey() const;
  /** What differs between the scene of key `was` and now, in words ("" when nothing). */
  static QString Difference(const QString& was, const QString& now);

private:
  QString CameraText() const;
  QString Parts(const char* what) const;
};

#endif
