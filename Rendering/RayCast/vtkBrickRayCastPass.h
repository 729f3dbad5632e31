/**
 * @class   vtkBrickRayCastPass
 * @brief   Carries BrickVertex's snippets and textures into VTK's ray-cast
 *          program.
 *
 * A vtkOpenGLRenderPass used only as VTK's hook into the GPU ray caster's
 * shader (it renders nothing itself): vtkBrickVertexVolumeMapper attaches it
 * to the volume's property keys for the duration of its own render call, so
 * the user's vtkVolume shader property is never edited and nothing lingers
 * after a mapper swap. It acts only for its owner mapper.
 *
 * - PreReplaceShaderValues() adds the declarations after
 *   //VTK::CustomUniforms::Dec, the ray start/end code at
 *   //VTK::DepthPass::Init (a tag VTK 9.2 never substitutes that runs after
 *   the ray set-up: jitter, //VTK::Terminate::Init, //VTK::Clipping::Init)
 *   and the interior leap at //VTK::DepthPass::Impl (the end of each loop
 *   iteration, before the ray advances; also never substituted).
 * - SetShaderParameters() binds the entry/exit depth textures every frame
 *   (shader rebuilds included) and sets the per-frame uniforms.
 * - GetShaderStageMTime() changes only when the injected text changes.
 *
 * @sa vtkBrickVertexVolumeMapper vtkBrickEntryExitRenderer
 */
#ifndef vtkBrickRayCastPass_h
#define vtkBrickRayCastPass_h

#include "vtkOpenGLRenderPass.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro
#include "vtkSmartPointer.h"               // For members

#include <string> // For the counting defines

class vtkMatrix4x4;
class vtkTextureObject;

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickRayCastPass : public vtkOpenGLRenderPass
{
public:
  static vtkBrickRayCastPass* New();
  vtkTypeMacro(vtkBrickRayCastPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The mapper whose ray-cast program this pass edits (not reference counted:
   * the mapper owns the pass).
   */
  void SetOwner(vtkAbstractMapper* owner) { this->Owner = owner; }

  /**
   * The textures to bind in the next frames.
   */
  void SetDepthTextures(vtkTextureObject* entry, vtkTextureObject* exit);

  /**
   * Normalized device coordinates to point-index coordinates (the inverse of
   * the matrix the entry/exit pass projected the bricks with), composed in
   * double on the CPU: the shader unprojects the depth textures with it
   * instead of a product of VTK's float matrices, whose rounding far from the
   * origin (world coordinates of 10^7) moves an entry or exit by voxels.
   */
  void SetWindowToIndex(vtkMatrix4x4* windowToIndex);

  /**
   * Whether the injected code applies (false: VTK's rays are left as they
   * are; switched with a uniform, so the shader is not rebuilt).
   */
  void SetSkipping(bool value) { this->Skipping = value; }

  /**
   * What a ray without a visible brick becomes: 0 discarded (transparent),
   * 1 one sample at its start (blend modes whose pixels are always opaque).
   */
  void SetEmptyRays(int mode) { this->EmptyRays = mode; }

  /**
   * Start rays where VTK starts them (the camera is inside a visible brick).
   */
  void SetEntryFromRayStart(bool value) { this->EntryFromRayStart = value; }

  /**
   * End rays where VTK ends them (only their start moves): for blend modes
   * whose pixel depends on the ray's last position.
   */
  void SetKeepRayEnd(bool value) { this->KeepRayEnd = value; }

  /**
   * Test controls (see vtkBrickVertexVolumeMapper::SetRayCastControl).
   */
  void SetControl(int control);
  int GetControl() const { return this->Control; }

  /**
   * Sample counting (shader text): off, or on for data with `components`
   * components (independent or not), counting non-empty samples too if
   * `nonEmpty` (composite and additive blending).
   */
  void SetCounting(bool enabled, int components, bool independent, bool nonEmpty);

  /**
   * Interior leaping over the bricks the cull dropped (shader text: a leap
   * switched off by a uniform still costs llvmpipe, which runs both sides of
   * a branch, about a fifth of a dense frame). `probeNext`: leap from the
   * next sample (not taken) rather than from the current one (taken;
   * isosurfaces).
   */
  void SetLeaping(bool enabled, bool probeNext);
  bool GetLeaping() const { return this->Leaping; }

  /**
   * Skipping within a tolerance (vtkBrickVertexVolumeMapper::
   * SetSkippingTolerance): with a texture, the leap also leaps over bricks
   * whose samples are faint, spending a per-ray budget. `costs` holds per
   * brick (one texel on the brick grid, RG float) the largest extinction
   * -log(1 - a) of a sample in it, corrected by VTK's opacity correction (R,
   * to multiply by sample distance / unit distance) and not (G); 0 for a
   * culled brick. `budget` is the opacity a ray may drop in all, each leap
   * weighted by the ray's transmittance and by what its earlier leaps left,
   * `inverseUnitDistance` 1 / ScalarOpacityUnitDistance. nullptr: exact
   * leaping only (the shader text of an exact frame). Only while leaping.
   */
  void SetFaintSkipping(vtkTextureObject* costs, double budget, double inverseUnitDistance);
  bool GetFaintSkipping() const { return this->FaintCosts != nullptr; }

  /**
   * Per-frame inputs of the leaping and counting code: the occupancy texture
   * (one texel per brick) and the mapping from texture coordinates to bricks.
   */
  void SetBrickLattice(vtkTextureObject* occupancy, const double textureToIndexScale[3],
    const double textureToIndexOffset[3], int brickCells, const int brickGrid[3]);

  /**
   * A volume split into texture blocks (SetPartitions, or a volume larger
   * than one 3D texture): VTK draws one block at a time, and each block's
   * texture coordinates span that block's points. The mapping to point
   * indices then comes from the uniforms VTK sets per block
   * (in_textureExtentsMin/Max, the block's point extent); `extentMin` is the
   * first point of the whole extent (point index 0 of the brick lattice).
   * Point data only (the mapper falls back for partitioned cell data). Part
   * of the shader text.
   */
  void SetTextureBlocks(bool blocks, const int extentMin[3]);

  /**
   * After the frame: release the texture units the frame used and forget
   * the textures (the pass outlives the frame in VTK's render-pass
   * bookkeeping, and must not keep GL resources alive there).
   */
  void EndFrame();

  void Render(const vtkRenderState*) override {}
  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;
  vtkMTimeType GetShaderStageMTime() override;

  /**
   * How many times VTK asked this pass to edit a ray-cast shader (tests).
   */
  int GetNumberOfShaderEdits() const { return this->ShaderEdits; }

protected:
  vtkBrickRayCastPass();
  ~vtkBrickRayCastPass() override;

  vtkAbstractMapper* Owner = nullptr;
  vtkSmartPointer<vtkTextureObject> Entry;
  vtkSmartPointer<vtkTextureObject> Exit;
  bool EntryFromRayStart = false;
  bool KeepRayEnd = false;
  bool Skipping = true;
  int EmptyRays = 0;
  int Control = 0;
  bool Leaping = false;
  int LeapProbe = 1;
  vtkSmartPointer<vtkTextureObject> FaintCosts;
  float FaintBudget = 0;
  float FaintInverseUnitDistance = 1;
  std::string CountingDefines; // empty: no counting
  vtkSmartPointer<vtkTextureObject> Occupancy;
  float TextureToIndexScale[3] = { 1, 1, 1 };
  float TextureToIndexOffset[3] = { 0, 0, 0 };
  float WindowToIndex[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 }; // column-major
  bool TextureBlocks = false;
  float ExtentMin[3] = { 0, 0, 0 };
  float BrickCells = 1;
  float BrickGrid[3] = { 1, 1, 1 };
  int ShaderEdits = 0;
  vtkTimeStamp ShaderText;

private:
  vtkBrickRayCastPass(const vtkBrickRayCastPass&) = delete;
  void operator=(const vtkBrickRayCastPass&) = delete;
};

#endif
