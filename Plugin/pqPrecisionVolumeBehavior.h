/**
 * @class pqPrecisionVolumeBehavior
 * @brief Gives the "Precision Volume" representation what ParaView 5.11 does
 * only for a representation named "Volume": when a user switches to it with
 * solid colouring, colour by the first single-component point array, rescale
 * the transfer functions to its range and show the scalar bar.
 */
#ifndef pqPrecisionVolumeBehavior_h
#define pqPrecisionVolumeBehavior_h

#include <QObject>
#include <QPointer>

class pqDataRepresentation;
class pqRepresentation;
class vtkEventQtSlotConnect;
class vtkObject;

class pqPrecisionVolumeBehavior : public QObject
{
  Q_OBJECT
public:
  explicit pqPrecisionVolumeBehavior(QObject* parent = nullptr);
  ~pqPrecisionVolumeBehavior() override;

  void onStartup();
  void onShutdown();

  /** The representation type this behaviour watches for. */
  static const char* RepresentationName() { return "Precision Volume"; }

  /** Applies the colouring defaults; true when something was changed. */
  static bool ApplyVolumeDefaults(pqDataRepresentation* repr);

private Q_SLOTS:
  void onRepresentationAdded(pqRepresentation* repr);
  // vtkEventQtSlotConnect slot form; clientData is the pqDataRepresentation.
  void onRepresentationTypeChanged(vtkObject* caller, unsigned long event, void* clientData);

private:
  vtkEventQtSlotConnect* Connections;
};

#endif
