#include "vtkBrickRayCastPass.h"

#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <string>

#include "vtkBrickRayCastCountDec.h"
#include "vtkBrickRayCastCountImpl.h"
#include "vtkBrickRayCastDec.h"
#include "vtkBrickRayCastInit.h"
#include "vtkBrickRayCastLeap.h"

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
void vtkBrickRayCastPass::SetWindowToIndex(vtkMatrix4x4* windowToIndex)
{
  // Column-major, as GLSL reads an untransposed mat4.
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      this->WindowToIndex[4 * c + r] = static_cast<float>(windowToIndex->GetElement(r, c));
    }
  }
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
  std::string defines = "#define BV_CONTROL " + std::to_string(this->Control) + "\n";
  if (this->TextureBlocks)
  {
    defines += "#define BV_TEXTURE_BLOCKS 1\n";
  }
  if (this->Leaping)
  {
    defines += "#define BV_LEAP_PROBE " + std::to_string(this->LeapProbe) + "\n";
    if (this->FaintCosts)
    {
      defines += "#define BV_FAINT 1\n";
    }
  }
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::CustomUniforms::Dec",
    "//VTK::CustomUniforms::Dec\n" + defines + vtkBrickRayCastDec);
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::DepthPass::Init",
    std::string("//VTK::DepthPass::Init\n") + vtkBrickRayCastInit);
  // At the end of each iteration, after the sample is classified and shaded
  // (and counted): the leap, just before VTK advances the ray.
  std::string iterationEnd = "//VTK::DepthPass::Impl\n";
  if (!this->CountingDefines.empty())
  {
    // Extensions must precede the code: right after the version line.
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::System::Dec",
      "//VTK::System::Dec\n#extension GL_ARB_shader_atomic_counters : require\n"
      "#extension GL_ARB_shader_image_load_store : require\n");
    // After computeOpacity() (declared at //VTK::ComputeOpacity::Dec).
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::DepthPeeling::Dec",
      "//VTK::DepthPeeling::Dec\n" + this->CountingDefines + vtkBrickRayCastCountDec);
    iterationEnd += vtkBrickRayCastCountImpl;
  }
  if (this->Leaping)
  {
    iterationEnd += vtkBrickRayCastLeap;
  }
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::DepthPass::Impl", iterationEnd);
  return true;
}

//------------------------------------------------------------------------------
void vtkBrickRayCastPass::SetLeaping(bool enabled, bool probeNext)
{
  const int probe = probeNext ? 1 : 0;
  if (enabled != this->Leaping || (enabled && probe != this->LeapProbe))
  {
    this->Leaping = enabled;
    this->LeapProbe = probe;
    this->ShaderText.Modified(); // different shader text: VTK must rebuild
  }
}

//------------------------------------------------------------------------------
void vtkBrickRayCastPass::SetFaintSkipping(
  vtkTextureObject* costs, double budget, double inverseUnitDistance)
{
  if ((costs != nullptr) != (this->FaintCosts != nullptr))
  {
    this->ShaderText.Modified(); // different shader text: VTK must rebuild
  }
  this->FaintCosts = costs;
  this->FaintBudget = static_cast<float>(budget);
  this->FaintInverseUnitDistance = static_cast<float>(inverseUnitDistance);
}

//------------------------------------------------------------------------------
void vtkBrickRayCastPass::SetCounting(bool enabled, int components, bool independent, bool nonEmpty)
{
  std::string defines;
  if (enabled)
  {
    defines = "#define BV_COMPONENTS " + std::to_string(components) + "\n#define BV_INDEPENDENT " +
      std::to_string(independent ? 1 : 0) + "\n#define BV_COUNT_NONEMPTY " +
      std::to_string(nonEmpty ? 1 : 0) + "\n";
  }
  if (defines != this->CountingDefines)
  {
    this->CountingDefines = defines;
    this->ShaderText.Modified(); // different shader text: VTK must rebuild
  }
}

//------------------------------------------------------------------------------
void vtkBrickRayCastPass::SetBrickLattice(vtkTextureObject* occupancy,
  const double textureToIndexScale[3], const double textureToIndexOffset[3], int brickCells,
  const int brickGrid[3])
{
  this->Occupancy = occupancy;
  for (int a = 0; a < 3; ++a)
  {
    this->TextureToIndexScale[a] = static_cast<float>(textureToIndexScale[a]);
    this->TextureToIndexOffset[a] = static_cast<float>(textureToIndexOffset[a]);
    this->BrickGrid[a] = static_cast<float>(brickGrid[a]);
  }
  this->BrickCells = static_cast<float>(brickCells);
}

//------------------------------------------------------------------------------
void vtkBrickRayCastPass::SetTextureBlocks(bool blocks, const int extentMin[3])
{
  if (blocks != this->TextureBlocks)
  {
    this->TextureBlocks = blocks;
    this->ShaderText.Modified(); // different shader text: VTK must rebuild
  }
  for (int a = 0; a < 3; ++a)
  {
    this->ExtentMin[a] = blocks ? static_cast<float>(extentMin[a]) : 0.0f;
  }
}

//------------------------------------------------------------------------------
bool vtkBrickRayCastPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  if (mapper != this->Owner)
  {
    return true;
  }
  // The entry/exit code maps depths to the brick lattice (SetBrickLattice).
  const bool skipping = this->Skipping && this->Entry && this->Exit && this->Occupancy;
  program->SetUniformi("bv_skipping", skipping ? 1 : 0);
  if (!this->CountingDefines.empty())
  {
    program->SetUniformi("bv_samplesPerPixel", 0); // image unit 0 (vtkBrickSampleCounter)
  }
  if (this->Occupancy)
  {
    this->Occupancy->Activate();
    program->SetUniformi("bv_occupancy", this->Occupancy->GetTextureUnit());
    if (this->TextureBlocks)
    {
      program->SetUniform3f("bv_extentMin", this->ExtentMin);
    }
    else
    {
      program->SetUniform3f("bv_textureToIndexScale", this->TextureToIndexScale);
      program->SetUniform3f("bv_textureToIndexOffset", this->TextureToIndexOffset);
    }
    program->SetUniformf("bv_brickCells", this->BrickCells);
    program->SetUniform3f("bv_brickGrid", this->BrickGrid);
  }
  if (this->Leaping && this->FaintCosts)
  {
    this->FaintCosts->Activate();
    program->SetUniformi("bv_faintCosts", this->FaintCosts->GetTextureUnit());
    program->SetUniformf("bv_faintBudget", this->FaintBudget);
    program->SetUniformf("bv_faintInverseUnitDistance", this->FaintInverseUnitDistance);
  }
  if (!this->Entry || !this->Exit)
  {
    return true;
  }
  this->Entry->Activate();
  this->Exit->Activate();
  program->SetUniformi("bv_entryDepth", this->Entry->GetTextureUnit());
  program->SetUniformi("bv_exitDepth", this->Exit->GetTextureUnit());
  program->SetUniformMatrix4x4("bv_windowToIndex", this->WindowToIndex);
  program->SetUniformi("bv_entryFromRayStart", this->EntryFromRayStart ? 1 : 0);
  program->SetUniformi("bv_keepRayEnd", this->KeepRayEnd ? 1 : 0);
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
void vtkBrickRayCastPass::EndFrame()
{
  // The faint-brick costs stay set between frames (the mapper sets them each
  // frame; whether they are set is part of the shader text).
  for (vtkTextureObject* texture :
    { this->Occupancy.Get(), this->FaintCosts.Get(), this->Entry.Get(), this->Exit.Get() })
  {
    if (texture)
    {
      texture->Deactivate();
    }
  }
  this->Occupancy = nullptr;
  this->Entry = nullptr;
  this->Exit = nullptr;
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
  os << indent << "KeepRayEnd: " << this->KeepRayEnd << "\n";
  os << indent << "Leaping: " << this->Leaping
     << (this->LeapProbe ? " (from the next sample)" : " (from the current sample)") << "\n";
  os << indent << "FaintSkipping: " << (this->FaintCosts ? "on" : "off") << ", budget "
     << this->FaintBudget << "\n";
  os << indent << "TextureBlocks: " << this->TextureBlocks << "\n";
  os << indent << "WindowToIndex (column-major):";
  for (float v : this->WindowToIndex)
  {
    os << " " << v;
  }
  os << "\n";
  os << indent << "EmptyRays: " << (this->EmptyRays ? "one sample" : "discarded") << "\n";
  os << indent << "ShaderEdits: " << this->ShaderEdits << "\n";
}
