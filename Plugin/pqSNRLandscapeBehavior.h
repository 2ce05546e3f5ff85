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
 */
#ifndef pqSNRLandscapeBehavior_h
#define pqSNRLandscapeBehavior_h

#include <QObject>

class pqPipelineSource;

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
};

#endif
