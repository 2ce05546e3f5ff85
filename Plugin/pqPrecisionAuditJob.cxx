#include "pqPrecisionAuditJob.h"

#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqView.h"
#include "vtkCamera.h"
#include "vtkPipelineProfileRenderer.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkNew.h"
#include "vtkRenderer.h"
#include "vtkSMEnumerationDomain.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"

#include <QJsonDocument>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>

namespace
{
// The enumeration text of an int property ("Ray Cast Only"), else "".
QString EnumerationText(vtkSMProxy* p, const char* name)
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

// VTK's mapper a stock Volume of this mode draws with, as the audit names it.
QString RendererOf(const QString& mode)
{
  if (mode == QLatin1String("Ray Cast Only"))
  {
    return "vtk-fixed-point";
  }
  if (mode == QLatin1String("Smart") || mode == QLatin1String("GPU Based") || mode.isEmpty())
  {
    return "vtk-gpu"; // Smart picks the GPU ray caster where OpenGL can (here always)
  }
  return QString();
}

// Whether the view's lights (as the scene read them: its renderer's
// switched-on lights) are VTK's default light kit, the lights the audit
// places for its camera: light for light, the same 18 numbers.
bool LitByDefaultLightKit(vtkPrecisionSceneSettings* scene)
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkLightKit> kit;
  kit->AddLightsToRenderer(renderer);
  vtkNew<vtkPrecisionSceneSettings> reference;
  vtkCollectionSimpleIterator it;
  renderer->GetLights()->InitTraversal(it);
  while (vtkLight* light = renderer->GetLights()->GetNextLight(it))
  {
    reference->AddLightCopy(light);
  }
  if (scene->GetLighting() == vtkPrecisionSceneSettings::LIGHT_KIT)
  {
    return true;
  }
  if (scene->GetLighting() != vtkPrecisionSceneSettings::EXPLICIT ||
    scene->GetNumberOfLights() != reference->GetNumberOfLights())
  {
    return false;
  }
  for (int i = 0; i < scene->GetNumberOfLights(); ++i)
  {
    double a[18], b[18];
    scene->GetLight(i, a);
    reference->GetLight(i, b);
    if (!std::equal(a, a + 18, b))
    {
      return false;
    }
  }
  return true;
}
} // namespace

pqPrecisionAuditJob::pqPrecisionAuditJob(const pqPrecisionAdvisorScene& scene, int longestSide, QObject* parent)
  : pqPrecisionJob(parent)
  , Scene(scene)
  , LongestSide(longestSide)
{
}

pqPrecisionAuditJob::~pqPrecisionAuditJob()
{
  if (this->Proxy)
  {
    this->Proxy->InvokeCommand("CancelAudit"); // the proxy's object joins its worker when it goes
  }
}

QString pqPrecisionAuditJob::Check(const pqPrecisionAdvisorScene& scene)
{
  if (scene.Kind != pqPrecisionAdvisorScene::STOCK_VOLUME || !scene.Port() || !scene.View())
  {
    return tr("select a volume shown as ParaView's \"Volume\" representation first.");
  }
  if (!scene.AuditRefusal.isEmpty())
  {
    // The audit's rule (DescribeAuditRefusals): what its exact reference
    // and simulation of VTK's mappers do not render is refused (the blend
    // modes but Composite, Nearest, cropping, clipping, until the audit
    // learns them).
    return tr("the scene has settings the audit's exact reference and simulation do not render (%1).")
      .arg(QString(scene.AuditRefusal).replace('\n', "; "));
  }
  if (scene.Settings->GetShade() && !LitByDefaultLightKit(scene.Settings))
  {
    return tr("the view is lit by other lights than ParaView's default light kit (the Light Inspector's "
              "lights, or the kit's settings changed); the audit lights a shaded volume by the default kit "
              "(its real renderer, simulation and reference alike).");
  }
  pqServer* server = scene.Port()->getServer();
  if (server && server->isRemote() && server->getNumberOfPartitions() > 1)
  {
    return tr("this view is composited from %1 server ranks by IceT; the dock audits one rank (audit the "
              "composited image with `precision-dvr audit --renderer paraview-icet-%1`).")
      .arg(server->getNumberOfPartitions());
  }
  vtkSMProxy* p = scene.Representation->getProxy();
  const QString mode = EnumerationText(p, "VolumeRenderingMode");
  if (RendererOf(mode).isEmpty())
  {
    return tr("the volume rendering mode \"%1\" has no audit (Smart, GPU Based and Ray Cast Only have).").arg(mode);
  }
  const std::string blend =
    vtkPipelineProfileRenderer::BlendModeRefusal(RendererOf(mode).toUtf8().constData(), scene.Settings->GetBlendMode());
  if (!blend.empty())
  {
    return tr("%1 (the mode \"%2\" renders with it).").arg(QString::fromStdString(blend), mode);
  }
  vtkSMPropertyHelper colour(p, "ColorArrayName");
  if (scene.Array.isEmpty() || colour.GetInputArrayAssociation() != 0 /* points */)
  {
    return tr("colour the volume by a point array first.");
  }
  if (scene.TransferFunction.isEmpty())
  {
    return tr("the representation has no colour map.");
  }
  if (scene.Parallel)
  {
    return tr("the view uses parallel projection; the audit takes perspective views.");
  }
  if (!vtkSMRenderViewProxy::SafeDownCast(scene.View()->getProxy()))
  {
    return tr("the view is not a render view.");
  }
  return QString();
}

QString pqPrecisionAuditJob::start()
{
  const QString why = Check(this->Scene);
  if (!why.isEmpty())
  {
    return this->Outcome = tr("Audit refused: %1").arg(why);
  }
  pqOutputPort* port = this->Scene.Port();
  vtkSMProxy* p = this->Scene.Representation->getProxy();
  auto* view = vtkSMRenderViewProxy::SafeDownCast(this->Scene.View()->getProxy());
  int viewSize[2] = { 0, 0 };
  vtkSMPropertyHelper(view, "ViewSize").Get(viewSize, 2);
  if (viewSize[0] < 1 || viewSize[1] < 1)
  {
    return this->Outcome = tr("Audit refused: the view has no size yet.");
  }
  auto* job = vtkSMSourceProxy::SafeDownCast(
    port->getServer()->proxyManager()->NewProxy("precision_dvr_helpers", "AuditJob"));
  if (!job)
  {
    return this->Outcome = tr("Audit: the server has no PrecisionDVR plugin (Tools > Manage Plugins, on the "
                              "server side).");
  }
  this->Proxy.TakeReference(job);
  // The view's aspect at most LongestSide a side: the same framing (the
  // view angle is vertical), fewer pixels.
  const double scale = std::min(1.0, this->LongestSide / static_cast<double>(std::max(viewSize[0], viewSize[1])));
  const int size[2] = { std::max(1, static_cast<int>(std::lround(viewSize[0] * scale))),
    std::max(1, static_cast<int>(std::lround(viewSize[1] * scale))) };
  vtkCamera* camera = view->GetActiveCamera();
  const QString mode = EnumerationText(p, "VolumeRenderingMode");
  const QString renderer = RendererOf(mode);
  const bool jitter = renderer == QLatin1String("vtk-gpu"); // ParaView's Volume always jitters its rays
  const double unit =
    p->GetProperty("ScalarOpacityUnitDistance") ? vtkSMPropertyHelper(p, "ScalarOpacityUnitDistance").GetAsDouble() : 0.0;
  vtkSMPropertyHelper(job, "Input").Set(port->getSource()->getProxy(), port->getPortNumber());
  vtkSMPropertyHelper(job, "ArrayName").Set(this->Scene.Array.toUtf8().constData());
  vtkSMPropertyHelper(job, "TransferFunctionJSON").Set(this->Scene.TransferFunction.toUtf8().constData());
  vtkSMPropertyHelper(job, "Renderer").Set(renderer.toUtf8().constData());
  vtkSMPropertyHelper(job, "ImageSize").Set(size, 2);
  vtkSMPropertyHelper(job, "CameraPosition").Set(camera->GetPosition(), 3);
  vtkSMPropertyHelper(job, "CameraFocalPoint").Set(camera->GetFocalPoint(), 3);
  vtkSMPropertyHelper(job, "CameraViewUp").Set(camera->GetViewUp(), 3);
  vtkSMPropertyHelper(job, "CameraViewAngle").Set(camera->GetViewAngle());
  vtkSMPropertyHelper(job, "SampleDistance").Set(0.0); // the still render's, from the data's spacing
  vtkSMPropertyHelper(job, "UnitDistance").Set(unit);
  vtkSMPropertyHelper(job, "Jitter").Set(jitter ? 1 : 0);
  // Lit as the view lights the volume: the audit's real renderer, its
  // simulation and its reference take the light kit or the headlight.
  vtkPrecisionSceneSettings* lit = this->Scene.Settings;
  const bool shade = lit->GetShade();
  vtkSMPropertyHelper(job, "Shade").Set(shade ? 1 : 0);
  vtkSMPropertyHelper(job, "LightKit").Set(shade ? 1 : 0); // Check: the view's lights are the default kit
  const double material[4] = { lit->GetAmbient(), lit->GetDiffuse(), lit->GetSpecular(), lit->GetSpecularPower() };
  vtkSMPropertyHelper(job, "Material").Set(material, 4);
  vtkSMPropertyHelper(job, "BlendMode").Set(lit->GetBlendMode());
  std::vector<double> iso(static_cast<size_t>(lit->GetNumberOfIsoValues()));
  for (size_t i = 0; i < iso.size(); ++i)
  {
    iso[i] = lit->GetIsoValue(static_cast<int>(i));
  }
  vtkSMPropertyHelper(job, "IsoValues").Set(iso.data(), static_cast<unsigned int>(iso.size()));
  const QString source = port->getSource()->getSMName();
  vtkSMPropertyHelper(job, "Source")
    .Set(QString("paraview: %1, %2 (%3), 1 rank").arg(source, this->Scene.Array, mode).toUtf8().constData());
  job->UpdateVTKObjects();
  this->Description = tr("%1 of %2 (%3): %4, unit distance %5, 1 rank, %6 x %7 of the %8 x %9 view%10")
                        .arg(this->Scene.Array, source, mode, renderer)
                        .arg(QString::number(unit, 'g', 6))
                        .arg(size[0])
                        .arg(size[1])
                        .arg(viewSize[0])
                        .arg(viewSize[1])
                        .arg(jitter ? tr(", rays jittered as ParaView's") : QString()) +
    (shade ? tr(", lit by the light kit") : QString());
  job->InvokeCommand("StartAudit");
  return QString();
}

pqPrecisionJob::States pqPrecisionAuditJob::poll()
{
  vtkSMSourceProxy* job = this->Proxy;
  if (!job)
  {
    return FAILED;
  }
  job->UpdatePropertyInformation(job->GetProperty("AuditState"));
  const int state = vtkSMPropertyHelper(job, "AuditState").GetAsInt();
  job->UpdatePropertyInformation(job->GetProperty("AuditMessage"));
  job->UpdatePropertyInformation(job->GetProperty("ElapsedSeconds"));
  this->Message = QString::fromUtf8(vtkSMPropertyHelper(job, "AuditMessage").GetAsString());
  this->Seconds = vtkSMPropertyHelper(job, "ElapsedSeconds").GetAsDouble();
  if (state == 1 /* AUDIT_RUNNING */)
  {
    return RUNNING;
  }
  job->UpdatePropertyInformation(); // the record, the folder and the error, set when the state was read
  this->Folder = QString::fromUtf8(vtkSMPropertyHelper(job, "OutputFolder").GetAsString());
  const QString seconds = QString::number(this->Seconds, 'f', 1);
  if (state == 2 /* AUDIT_DONE */)
  {
    QJsonParseError parse;
    const QJsonDocument doc =
      QJsonDocument::fromJson(QByteArray(vtkSMPropertyHelper(job, "ResultJSON").GetAsString()), &parse);
    if (!doc.isObject())
    {
      this->Outcome = tr("Audit failed: its record does not parse (%1).").arg(parse.errorString());
      return FAILED;
    }
    this->Result = doc.object();
    this->Outcome = tr("Audited %1 in %2 s. Images: %3/out").arg(this->Description, seconds, this->Folder);
    return DONE;
  }
  const QString error = QString::fromUtf8(vtkSMPropertyHelper(job, "LastError").GetAsString());
  if (state == 4 /* AUDIT_CANCELLED */ || this->Cancelled)
  {
    this->Outcome = tr("Audit cancelled after %1 s.").arg(seconds);
    return CANCELLED;
  }
  this->Outcome = tr("Audit failed after %1 s: %2").arg(seconds, error.isEmpty() ? tr("no message") : error);
  return FAILED;
}

void pqPrecisionAuditJob::cancel()
{
  this->Cancelled = true;
  if (this->Proxy)
  {
    this->Proxy->InvokeCommand("CancelAudit");
  }
}

QString pqPrecisionAuditJob::progress() const
{
  if (this->Cancelled)
  {
    return tr("Cancelling the audit...");
  }
  // The engine's last line says what it does (real, simulated, reference...);
  // comma lists get spaces to wrap at.
  QString line = this->Message;
  line.replace(QRegularExpression(",(?=\\S)"), ", ");
  // The record's numbers round-trip (s=4.056168151475392); six digits
  // read better here (QString::number: no locale).
  static const QRegularExpression longNumber("\\d+\\.\\d{7,}");
  for (QRegularExpressionMatch m = longNumber.match(line); m.hasMatch(); m = longNumber.match(line, m.capturedStart()))
  {
    const QString shorter = QString::number(m.captured(0).toDouble(), 'g', 6);
    line.replace(m.capturedStart(), m.capturedLength(), shorter);
    if (shorter.length() >= m.capturedLength())
    {
      break; // nothing shorter: stop rather than loop
    }
  }
  return tr("Auditing %1... %2 s%3")
    .arg(this->Description)
    .arg(QString::number(this->Seconds, 'f', 0))
    .arg(line.isEmpty() ? QString() : "\n" + line.left(200));
}
