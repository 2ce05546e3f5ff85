/**
 * The transfer function of a colour map and an opacity function as
 * ParaView's own preset JSON (its real colour space, HSV wrap, log scale,
 * with the opacity function's points): what the colour-map editor's Save
 * writes, and what vtkPrecisionTransferFunction parses. Shared by the
 * advisor dock (the scene it fits) and the landscape filter's defaults.
 */
#ifndef pqPrecisionTransferFunction_h
#define pqPrecisionTransferFunction_h

#include <QString>

class pqDataRepresentation;
class pqOutputPort;
class vtkSMProxy;

/** Empty when lut is null or has no state. */
QString pqPrecisionTransferFunctionJSON(vtkSMProxy* lut, vtkSMProxy* opacity);

/**
 * The transfer function a user sees on an output port: that of its
 * representation in the active view when it is coloured by an array, else
 * the colour map and opacity function ParaView keeps for the port's active
 * point scalars (created as colouring by them would). Empty when the port
 * has no point scalars.
 */
QString pqPrecisionTransferFunctionOf(pqOutputPort* port);

#endif
