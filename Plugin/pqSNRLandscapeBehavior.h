/**
 * @class pqSNRLandscapeBehavior
 * @brief A new SNR Error Landscape takes its input's transfer function: when
 * one is created (Filters menu, Python shell) with no TransferFunctionJSON,
 * the colour map and opacity function the user sees on the input (or those
 * ParaView keeps for its active scalars) are written into the property as
 * preset JSON, visible and editable in the panel, saved with the state.
 * A snapshot, not a link: later edits of the colour map do not re-run a
 * landscape of hundreds of renders. Not while a state file loads (the state
 * holds the landscape's own transfer function).
 *
 * Its outputs open as the CLI's figures, each in a view made for it: the
 * heat map (port 0) coloured by SNR_dB in a 2-D render view of its own
 * (never the volume's 3-D view: made at the landscape's first Apply in the
 * GUI, in a layout tab of its own, active while ParaView shows the
 * outputs), framed on the whole image with the s (or q) axis stretched to
 * the shape of the view, the axes labelled in the data's values, the colour
 * legend beside it, and
 * the contours (port 4: 10 dB iso-lines, p = 11 / 24) drawn over it; the
 * curves (port 3) in a line chart beside it of SNR against p over the
 * landscape's p range, its key top left, away from the curves. After an aborted run it
 * changes the hidden RunToken, so that Apply lights up and goes on from the
 * cache. pqLandscapeAbortGate makes the status bar's abort button work on
 * its runs.
 *
 * A new Precision Reference Comparison takes the scene of its input's
 * Precision Volume in the active view (pqReferenceComparison.h), its
 * difference image opens labelled, and the abort button stops it too.
 *
 * With a test probe, ParaView's Apply button "Accept", the status bar's
 * "AbortButton" and the plan's "LandscapePlanText" are among the widgets it
 * reports (pqTestProbe), for the GUI tests that click them.
 */
#ifndef pqSNRLandscapeBehavior_h
#define pqSNRLandscapeBehavior_h

#include <QMap>
#include <QObject>
#include <QPointer>

#include "pqPipelineSource.h" // QPointer members need the whole types
#include "pqView.h"

class pqDataRepresentation;
class pqLandscapeAbortGate;
class pqPipelineSource;
class pqOutputPort;
class pqRepresentation;
class pqServer;
class vtkPVDataInformation;

class pqSNRLandscapeBehavior : public QObject
{
  Q_OBJECT
public:
  explicit pqSNRLandscapeBehavior(QObject* parent = nullptr);
  ~pqSNRLandscapeBehavior() override;

  void onStartup();
  void onShutdown();

  /** Fills the landscape's TransferFunctionJSON from its input; true when it did. */
  static bool TakeInputTransferFunction(pqPipelineSource* landscape);

private Q_SLOTS:
  void onSourceAdded(pqPipelineSource* source);
  void onLandscapeUpdated(pqPipelineSource* source);
  void onComparisonAdded(pqPipelineSource* comparison);
  void onRepresentationAdded(pqRepresentation* repr);
  void labelLandscapeOutput(pqDataRepresentation* repr);

private:
  void watchForAbort(pqPipelineSource* source);
  pqView* heatMapView(pqPipelineSource* landscape, pqServer* server);
  void prepareHeatMapView(pqPipelineSource* landscape);
  struct FirstApply
  {
    pqSNRLandscapeBehavior* Behavior;
    QPointer<pqPipelineSource> Landscape;
  };
  pqLandscapeAbortGate* AbortGate = nullptr;
  QMap<pqPipelineSource*, QPointer<pqView>> HeatMapViews;
};

#endif
