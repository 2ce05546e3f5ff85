#include "PrecisionImageDisplay.h"

#include "vtkOpenGLError.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"

namespace
{
const char* const VertexShader = "//VTK::System::Dec\n"
                                 "in vec4 vertexMC;\n"
                                 "in vec2 tcoordMC;\n"
                                 "out vec2 tcoordVC;\n"
                                 "void main()\n"
                                 "{\n"
                                 "  tcoordVC = tcoordMC;\n"
                                 "  gl_Position = vertexMC;\n"
                                 "}\n";
const char* const FragmentShader = "//VTK::System::Dec\n"
                                   "//VTK::Output::Dec\n"
                                   "in vec2 tcoordVC;\n"
                                   "uniform sampler2D source;\n"
                                   "void main()\n"
                                   "{\n"
                                   "  gl_FragData[0] = texture2D(source, tcoordVC);\n"
                                   "}\n";
}

PrecisionImageDisplay::PrecisionImageDisplay() = default;

PrecisionImageDisplay::~PrecisionImageDisplay()
{
  delete this->Shader;
}

void PrecisionImageDisplay::Draw(vtkRenderer* ren, vtkVolume* vol, int width, int height,
  const unsigned char* rgba, unsigned long long version)
{
  vtkOpenGLRenderWindow* ctx = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!ctx || width < 1 || height < 1)
  {
    return;
  }
  vtkOpenGLClearErrorMacro();
  if (!this->Uploaded || this->UploadedContext != ctx || this->UploadedVersion != version ||
    this->Texture->GetHandle() == 0)
  {
    this->Texture->SetContext(ctx);
    this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
    this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
    this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Texture->Create2DFromRaw(width, height, 4, VTK_UNSIGNED_CHAR, const_cast<unsigned char*>(rgba));
    this->UploadedContext = ctx;
    this->UploadedVersion = version;
    this->Uploaded = true;
  }

  // The depth of the volume's centre, so geometry in front hides it.
  ren->SetWorldPoint(vol->GetCenter()[0], vol->GetCenter()[1], vol->GetCenter()[2], 1.0);
  ren->WorldToDisplay();
  const float depth = static_cast<float>(ren->GetDisplayPoint()[2]);
  // The quad covers the viewport exactly and its texture coordinates run
  // from the texture's edge to its edge: pixel centre (i + 1/2) / n is texel
  // centre i when the image has the viewport's size.
  float verts[12] = { -1.f, -1.f, depth, 1.f, -1.f, depth, 1.f, 1.f, depth, -1.f, 1.f, depth };
  float tcoords[8] = { 0.f, 0.f, 1.f, 0.f, 1.f, 1.f, 0.f, 1.f };

  if (!this->Shader)
  {
    this->Shader = new vtkOpenGLHelper;
    this->Shader->Program = ctx->GetShaderCache()->ReadyShaderProgram(VertexShader, FragmentShader, "");
    this->Shader->VAO->ShaderProgramChanged();
    this->Shader->ShaderSourceTime.Modified();
  }
  else
  {
    ctx->GetShaderCache()->ReadyShaderProgram(this->Shader->Program);
  }
  if (!this->Shader->Program)
  {
    return;
  }
  vtkOpenGLState* state = ctx->GetState();
  state->vtkglDepthMask(GL_FALSE); // test against the depth buffer, do not write it
  state->vtkglEnable(GL_BLEND);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlend(state);
  state->vtkglBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA); // premultiplied colours
  this->Texture->Activate();
  this->Shader->Program->SetUniformi("source", this->Texture->GetTextureUnit());
  vtkOpenGLRenderUtilities::RenderQuad(verts, tcoords, this->Shader->Program, this->Shader->VAO);
  this->Texture->Deactivate();
  state->vtkglDepthMask(GL_TRUE);
  vtkOpenGLCheckErrorMacro("failed after drawing the precision image");
}

void PrecisionImageDisplay::ReleaseGraphicsResources(vtkWindow* win)
{
  this->Uploaded = false;
  this->Texture->ReleaseGraphicsResources(win);
  if (this->Shader)
  {
    this->Shader->ReleaseGraphicsResources(win);
    delete this->Shader;
    this->Shader = nullptr;
  }
}
