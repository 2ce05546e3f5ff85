// pqPrecisionAdvisorDock's "Audit this Volume", its first phases (the
// command's run and its results: pqPrecisionAdvisorDockAudit.cxx): whether
// the stock Volume can be audited, the view's scene as `precision-dvr
// audit` takes it, the folder and the arguments, the volume written by a
// worker thread.
#include "pqPrecisionAdvisorDock.h"
#include "pqPrecisionTransferFunction.h"

#include "pqActiveObjects.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqView.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPVDataInformation.h"
#include "vtkPointData.h"
#include "vtkSMEnumerationDomain.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSmartPointer.h"
#include "vtkXMLImageDataWriter.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QVBoxLayout>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>


namespace
{
// Locale-free numbers: 'g' with 17 digits round-trips a double.
QString exact(double v)
{
  return QString::number(v, 'g', 17);
}

QString triple(const double v[3])
{
  return exact(v[0]) + "," + exact(v[1]) + "," + exact(v[2]);
}

// The enumeration text of an int property ("Ray Cast Only"), else "".
QString enumerationText(vtkSMProxy* p, const char* name)
{
  vtkSMProperty* prop = p ? p->GetProperty(name) : nullptr;
  if (!prop)
  {
    return QString();
  }
  const int value = vtkSMPropertyHelper(prop).GetAsInt();
  if (auto* domain = prop->FindDomain<vtkSMEnumerationDomain>())
  {
    for (unsigned int i = 0; i < domain->GetNumberOfEntries(); ++i)
    {
      if (domain->GetEntryValue(i) == value)
      {
        return QString(domain->GetEntryText(i));
      }
    }
  }
  return QString::number(value);
}

// The sample distance of a still render of the stock Volume representation
// (vtkSmartVolumeMapper: LockSampleDistanceToInputSpacing on, automatic
// adjustment off in still renders; docs/audit.md, paraview-icet-N): VTK's
// vtkVolumeMapper::SpacingAdjustedSampleDistance as a float, or the smart
// mapper's float (sx + sy + sz) / 6 when the two are within 0.1%.
double stillSampleDistance(const double spacing[3], const int extent[6])
{
  const double half = (spacing[0] + spacing[1] + spacing[2]) / 6.0;
  double dist = half;
  const double cells = static_cast<double>(extent[1] - extent[0]) * (extent[3] - extent[2]) * (extent[5] - extent[4]);
  const double avgNumVoxels = std::pow(cells, 0.333);
  if (avgNumVoxels < 100)
  {
    dist *= 0.01 + (1 - 0.01) * avgNumVoxels / 100;
  }
  const float d = static_cast<float>(dist);
  const float sample = static_cast<float>(half);
  return (sample / d < 0.999f || sample / d > 1.001f) ? d : sample;
}
} // namespace

// What one audit renders, as gathered from the representation and view.
struct pqPrecisionAdvisorDock::AuditRequest
{
  pqOutputPort* Port = nullptr;
  pqView* View = nullptr;
  vtkImageData* Image = nullptr;
  vtkDataArray* Array = nullptr;
  QString ArrayName, Mode, Renderer, TransferFunction;
  vtkCamera* Camera = nullptr;
  int ViewSize[2] = { 0, 0 };
  int Width = 0, Height = 0;
  double Spacing[3] = { 1, 1, 1 };
  int Extent[6] = { 0, 0, 0, 0, 0, 0 };
  double SampleDistance = 0.0, Unit = 1.0;
};

// Whether the audit's renderers can render this representation as ParaView
// does, and what it renders: the image, its coloured array, the mapper.
QString pqPrecisionAdvisorDock::checkAuditedVolume(AuditRequest& r)
{
  pqDataRepresentation* repr = this->Representation;
  r.Port = repr ? repr->getOutputPortFromInput() : nullptr;
  r.View = repr ? repr->getView() : nullptr;
  pqOutputPort* port = r.Port;
  pqView* view = r.View;
  if (!isStockVolume(repr) || !port || !view)
  {
    return tr("select a volume shown as ParaView's \"Volume\" representation first.");
  }
  if (repr->getServer() && repr->getServer()->isRemote())
  {
    return tr("auditing needs the built-in session (this data is on a remote server).");
  }
  vtkSMProxy* p = repr->getProxy();
  auto* alg = vtkAlgorithm::SafeDownCast(port->getSource()->getProxy()->GetClientSideObject());
  vtkImageData* image = r.Image = alg ? vtkImageData::SafeDownCast(alg->GetOutputDataObject(port->getPortNumber())) : nullptr;
  if (!image || image->GetNumberOfPoints() < 2)
  {
    return tr("the representation's input is not image data.");
  }
  // The mapper and what the audit's renderers cannot do.
  const QString mode = r.Mode = enumerationText(p, "VolumeRenderingMode");
  QString& renderer = r.Renderer;
  if (mode == QLatin1String("Ray Cast Only"))
  {
    renderer = "vtk-fixed-point";
  }
  else if (mode == QLatin1String("Smart") || mode == QLatin1String("GPU Based") || mode.isEmpty())
  {
    renderer = "vtk-gpu"; // Smart picks the GPU ray caster where OpenGL can (here always)
  }
  else
  {
    return tr("the volume rendering mode \"%1\" has no audit (Smart, GPU Based and Ray Cast Only have).")
                    .arg(mode);
  }
  if (p->GetProperty("Shade") && vtkSMPropertyHelper(p, "Shade").GetAsInt() != 0)
  {
    return tr("Shade is on; the audit's renderers do not light the volume (turn Shade off).");
  }
  const QString blend = enumerationText(p, "BlendMode");
  if (!blend.isEmpty() && blend != QLatin1String("Composite"))
  {
    return tr("blend mode \"%1\": only Composite is audited.").arg(blend);
  }
  if (p->GetProperty("UseSeparateOpacityArray") && vtkSMPropertyHelper(p, "UseSeparateOpacityArray").GetAsInt())
  {
    return tr("a separate opacity array is not audited.");
  }
  vtkSMPropertyHelper colour(p, "ColorArrayName");
  const QString arrayName = r.ArrayName = colour.GetInputArrayNameToProcess();
  if (arrayName.isEmpty() || colour.GetInputArrayAssociation() != 0 /* points */)
  {
    return tr("colour the volume by a point array first.");
  }
  vtkDataArray* array = r.Array = image->GetPointData()->GetArray(arrayName.toUtf8().constData());
  if (!array || array->GetNumberOfComponents() != 1)
  {
    return tr("the colour array '%1' is not a one-component point array.").arg(arrayName);
  }
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  if (direction && !direction->IsIdentity())
  {
    return tr("the image has a direction matrix; the audit takes axis-aligned images.");
  }
  return QString();
}

// The view's framing at most AuditSize pixels a side, and the distances a
// still render of the stock representation uses.
QString pqPrecisionAdvisorDock::frameAudit(AuditRequest& r)
{
  vtkSMProxy* p = this->Representation->getProxy();
  pqView* view = r.View;
  auto* rv = vtkSMRenderViewProxy::SafeDownCast(view->getProxy());
  vtkCamera* camera = r.Camera = rv ? rv->GetActiveCamera() : nullptr;
  if (!camera)
  {
    return tr("the view is not a render view.");
  }
  if (camera->GetParallelProjection())
  {
    return tr("the view uses parallel projection; the audit takes perspective views.");
  }
  const QString tf = r.TransferFunction = this->transferFunctionJSON();
  if (tf.isEmpty())
  {
    return tr("the representation has no colour map.");
  }
  int* viewSize = r.ViewSize;
  vtkSMPropertyHelper(view->getProxy(), "ViewSize").Get(viewSize, 2);
  if (viewSize[0] < 1 || viewSize[1] < 1)
  {
    return tr("the view has no size yet.");
  }
  // The view's aspect at most AuditSize a side: the same framing (the view
  // angle is vertical), fewer pixels.
  const double scale = std::min(1.0, this->AuditSize->value() / static_cast<double>(std::max(viewSize[0], viewSize[1])));
  r.Width = std::max(1, static_cast<int>(std::lround(viewSize[0] * scale)));
  r.Height = std::max(1, static_cast<int>(std::lround(viewSize[1] * scale)));
  r.Image->GetSpacing(r.Spacing);
  r.Image->GetExtent(r.Extent);
  const double sampleDistance = r.SampleDistance = stillSampleDistance(r.Spacing, r.Extent);
  const double unit = r.Unit = p->GetProperty("ScalarOpacityUnitDistance")
    ? vtkSMPropertyHelper(p, "ScalarOpacityUnitDistance").GetAsDouble()
    : 1.0;
  if (!(sampleDistance > 0) || !(unit > 0))
  {
    return tr("the sample distance (%1) or unit distance (%2) is not positive.")
                    .arg(sampleDistance)
                    .arg(unit);
  }
  const QString program = auditLauncher();
  if (!QFileInfo(program).isExecutable())
  {
    return tr("no precision-dvr command at %1 (set PDVR_AUDIT_LAUNCHER to bin/precision-dvr).").arg(program);
  }
  return QString();
}

// This audit's folder (the previous one's goes), its transfer function and
// the command's arguments.
QString pqPrecisionAdvisorDock::prepareAuditFiles(const AuditRequest& r)
{
  // This audit's folder; the previous one's goes.
  if (!this->AuditDir.isEmpty())
  {
    QDir(this->AuditDir).removeRecursively();
  }
  QTemporaryDir dir(QDir::tempPath() + "/precisiondvr-audit-XXXXXX");
  if (!dir.isValid())
  {
    return tr("cannot make a folder in %1.").arg(QDir::tempPath());
  }
  dir.setAutoRemove(false);
  this->AuditDir = dir.path();
  QFile tfFile(this->AuditDir + "/transfer-function.json");
  if (!tfFile.open(QIODevice::WriteOnly) || tfFile.write(r.TransferFunction.toUtf8()) < 0)
  {
    return tr("cannot write %1.").arg(tfFile.fileName());
  }
  tfFile.close();
  const QString source = r.Port->getSource()->getSMName();
  const QString volumeFile = this->AuditDir + "/volume.vti";
  vtkCamera* camera = r.Camera;
  double position[3], focal[3], up[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  this->AuditArgs = QStringList{ "audit", "--renderer", r.Renderer, "--data", volumeFile, "--tf", tfFile.fileName(),
    "--size", QString("%1x%2").arg(r.Width).arg(r.Height), "--camera-position", triple(position), "--focal-point", triple(focal),
    "--view-up", triple(up), "--view-angle", exact(camera->GetViewAngle()), "--sample-distance",
    exact(r.SampleDistance), "--unit-distance", exact(r.Unit), "--source",
    QString("paraview: %1, %2 (%3), 1 rank").arg(source, r.ArrayName, r.Mode.isEmpty() ? QString("?") : r.Mode), "--out",
    this->AuditDir + "/out" };
  if (r.Renderer == QLatin1String("vtk-gpu"))
  {
    this->AuditArgs << "--jitter"; // ParaView's Volume representation always jitters its rays
  }
  this->AuditScene = tr("%1 of %2 (%3): %4, sample distance %5, unit distance %6, 1 rank, %7 x %8 of the "
                        "%9 x %10 view%11")
                       .arg(r.ArrayName, source, r.Mode, r.Renderer)
                       .arg(QString::number(r.SampleDistance, 'g', 6))
                       .arg(QString::number(r.Unit, 'g', 6))
                       .arg(r.Width)
                       .arg(r.Height)
                       .arg(r.ViewSize[0])
                       .arg(r.ViewSize[1])
                       .arg(r.Renderer == QLatin1String("vtk-gpu") ? tr(", rays jittered as ParaView's") : QString());

  return QString();
}

// The input's structure and its coloured array as the active scalars,
// copied now (so that the pipeline may go on) and written by a worker thread.
void pqPrecisionAdvisorDock::writeAuditVolume(const AuditRequest& r)
{
  const QString volumeFile = this->AuditDir + "/volume.vti";
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->SetOrigin(r.Image->GetOrigin());
  copy->SetSpacing(r.Spacing);
  int extent[6];
  std::copy(r.Extent, r.Extent + 6, extent);
  copy->SetExtent(extent);
  vtkSmartPointer<vtkDataArray> scalars;
  scalars.TakeReference(r.Array->NewInstance());
  scalars->DeepCopy(r.Array);
  scalars->SetName(r.Array->GetName());
  copy->GetPointData()->SetScalars(scalars);
  const std::string path = volumeFile.toStdString();
  this->AuditWrite = std::async(std::launch::async, [copy, path]() {
    vtkNew<vtkXMLImageDataWriter> writer;
    vtkNew<vtkCallbackCommand> quiet; // no messages from this thread (VTK's go to a GUI widget)
    writer->AddObserver(vtkCommand::ErrorEvent, quiet);
    writer->AddObserver(vtkCommand::WarningEvent, quiet);
    writer->SetInputData(copy);
    writer->SetFileName(path.c_str());
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToNone();
    if (!writer->Write() || writer->GetErrorCode() != 0)
    {
      return std::string("cannot write ") + path + " (disk full?)";
    }
    return std::string();
  });
}

void pqPrecisionAdvisorDock::auditVolume()
{
  if (this->AuditProcess || this->AuditWrite.valid())
  {
    return;
  }
  this->AuditError.clear();
  AuditRequest r;
  QString why = this->checkAuditedVolume(r);
  if (why.isEmpty())
  {
    why = this->frameAudit(r);
  }
  if (why.isEmpty())
  {
    why = this->prepareAuditFiles(r);
  }
  if (!why.isEmpty())
  {
    this->AuditError = why;
    this->AuditStatus->setText(tr("Audit: %1").arg(why));
    this->writeState();
    return;
  }
  this->writeAuditVolume(r);
  this->AuditCancelled = false;
  this->AuditStatus->setStyleSheet(QString());
  this->AuditResult = QJsonObject();
  this->AuditSummary->clear();
  this->AuditTable->setRowCount(0);
  this->AuditTable->setVisible(false);
  this->AuditClock.start();
  this->AuditSincePoll.start();
  this->AuditLongestGapMs = 0.0;
  this->AuditStatus->setText(tr("Writing the volume..."));
  this->AuditPoll.start();
  this->refreshAudit();
  this->writeState();
}

