#include "vtkBrickRayCastPass.h"

#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <string>

#include "vtkBrickRayCastDec.h"
#include "vtkBrickRayCastInit.h"

vtkStandardNewMacro(vtkBrickRayCastPass);

//------------------------------------------------------------------------------
vtkBrickRayCastPass::vtkBrickRayCastPass()
{
  // The mapper sizes its ImageSampleDistance framebuffer by the last pass's
  // draw buffers; 0 would leave it incomplete.
  this->ActiveDrawBuffers = 1;
  this->ShaderText.Modified();
}

//------------------------------------------------------------------------------
vtkBrickRayCastPass::~vtkBrickRayCastPass() = default;

//------------------------------------------------------------------------------
void vtkBrickRayCastPass::SetDepthTextures(vtkTextureObject* entry, vtkTextureObject* exit)
{
  this->Entry = entry;
  this->Exit = exit;
}

//------------------------------------------------------------------------------
bool vtkBrickRayCastPass::PreReplaceShaderValues(std::string&, std::string&,
  std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp*)
{
  if (mapper != this->Owner)
  {
    return true;
  }
  ++this->ShaderEdits;
  // Keep VTK's tags: VTK substitutes the first afterwards; the second it
  // never substitutes in 9.2, so the code stays where the tag is.
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::CustomUniforms::Dec",
    std::string("//VTK::CustomUniforms::Dec\n#define BV_CONTROL ") +
      std::to_string(this->Control) + "\n" + vtkBrickRayCastDec);
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::DepthPass::Init",
    std::string("//VTK::DepthPass::Init\n") + vtkBrickRayCastInit);
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickRayCastPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  if (mapper != this->Owner)
  {
    return true;
  }
  program->SetUniformi("bv_skipping", this->Skipping && this->Entry && this->Exit ? 1 : 0);
  if (!this->Entry || !this->Exit)
  {
    return true;
  }
  this->Entry->Activate();
  this->Exit->Activate();
  program->SetUniformi("bv_entryDepth", this->Entry->GetTextureUnit());
  program->SetUniformi("bv_exitDepth", this->Exit->GetTextureUnit());
  program->SetUniformi("bv_entryFromRayStart", this->EntryFromRayStart ? 1 : 0);
  program->SetUniformi("bv_emptyRays", this->EmptyRays);
  return true;
}

//------------------------------------------------------------------------------
void vtkBrickRayCastPass::SetControl(int control)
{
  if (control != this->Control)
  {
    this->Control = control;
    this->ShaderText.Modified(); // different shader text: VTK must rebuild
  }
}

//------------------------------------------------------------------------------
void vtkBrickRayCastPass::DeactivateTextures()
{
  if (this->Entry)
  {
    this->Entry->Deactivate();
  }
  if (this->Exit)
  {
    this->Exit->Deactivate();
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkBrickRayCastPass::GetShaderStageMTime()
{
  return this->ShaderText.GetMTime();
}

//------------------------------------------------------------------------------
void vtkBrickRayCastPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Skipping: " << this->Skipping << "\n";
  os << indent << "EntryFromRayStart: " << this->EntryFromRayStart << "\n";
  os << indent << "EmptyRays: " << (this->EmptyRays ? "one sample" : "discarded") << "\n";
  os << indent << "ShaderEdits: " << this->ShaderEdits << "\n";
}
