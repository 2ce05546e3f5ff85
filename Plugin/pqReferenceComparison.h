/**
 * The Precision Reference Comparison in the GUI: what the advisor dock's
 * Compare button and a comparison made from the Filters menu share.
 *
 * pqConfigureReferenceComparison gives a comparison the scene of a Precision
 * Volume representation: its numeric properties (the same names), array,
 * transfer function (with the colour map's steps) and its view's camera, at
 * the view's aspect with at most 400 pixels a side (the reference renders
 * in MPFR; Image Size can be raised in the panel). pqLabelReferenceComparison
 * shows the difference image as a ParaView user reads it: coloured by
 * log10 of the error per pixel, a 2-D view, a scalar bar whose title holds
 * the measured and the predicted SNR. pqReferenceComparisonResult reads
 * them from the output's data information (so it works with a remote
 * server too).
 */
#ifndef pqReferenceComparison_h
#define pqReferenceComparison_h

#include <QString>

class pqDataRepresentation;
class pqPipelineSource;
class vtkSMProxy;

/** The XML name of the comparison's proxy. */
extern const char* const pqReferenceComparisonXMLName;

/**
 * The annotation of a comparison configured for its scene before it was
 * registered (the dock's Compare): not to be set again from the active view.
 */
extern const char* const pqReferenceComparisonConfiguredAnnotation;

/** The largest side of a comparison made from a view. */
constexpr int pqReferenceComparisonLongestSide = 400;

/**
 * The values of the representation's properties a comparison copies, as
 * text (what a comparison's result depends on; the back-end and threads,
 * which give the same bits, are left out).
 */
QString pqComparedSettingsText(vtkSMProxy* representation);

/** Empty, or why the representation's scene could not be taken. */
QString pqConfigureReferenceComparison(vtkSMProxy* comparison, pqDataRepresentation* shown);

/**
 * Colours and camera of the difference image (port 0) when first shown; the
 * scalar bar's title with the SNRs every time.
 */
void pqLabelReferenceComparison(pqDataRepresentation* difference, bool firstShown);

/** What a comparison measured (its output's field data). */
struct pqReferenceComparisonNumbers
{
  double Measured = 0.0, Predicted = 0.0; // SNR (dB)
  double P = 0.0, S = 0.0, ReferenceS = 0.0;
};

/** False until the comparison has a result. */
bool pqReferenceComparisonResult(pqPipelineSource* comparison, pqReferenceComparisonNumbers* numbers);

#endif
