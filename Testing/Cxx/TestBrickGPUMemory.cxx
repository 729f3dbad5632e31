// The mapper's GPU memory counters (GetGPUMemorySize, GetBrickGPUMemorySize)
// against what OpenGL itself reports, without vendor extensions: every live
// buffer (GL_BUFFER_SIZE), texture (level-0 size times the bits of its
// components, per target) and renderbuffer in a context is summed, in a
// window rendered by this mapper and in one rendered by VTK's mapper with
// the same scene and size; the difference is what this mapper holds beyond
// the superclass, and the counter must equal it to the byte. Also: the brick
// part against the sizes the compact layout implies for a known brick grid,
// its growth with the number of bricks (brick size 8 -> 4), release to 0
// after ReleaseGraphicsResources(), sample counting's buffers, and a
// partitioned volume.
#include "bvTestRendering.h"

#include "vtkBrickCuller.h"
#include "vtkBrickVertexVolumeMapper.h"
#include "vtkSparseVolumeSource.h"

#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageCast.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtk_glew.h>

#include <iostream>
#include <set>
#include <string>

namespace
{
// Bytes per texel of the bound texture's level 0, from the sizes GL reports.
GLint64 TexelBits(GLenum target)
{
  const GLenum sizes[] = { GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE,
    GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_DEPTH_SIZE, GL_TEXTURE_STENCIL_SIZE };
  GLint64 bits = 0;
  for (GLenum size : sizes)
  {
    GLint value = 0;
    glGetTexLevelParameteriv(target, 0, size, &value);
    bits += value;
  }
  return bits;
}

// Storage of every buffer, texture and renderbuffer alive in the current
// context (names 1 .. 16383), in bytes.
GLint64 GLStorageBytes()
{
  while (glGetError() != GL_NO_ERROR)
  {
  }
  GLint64 total = 0;
  const GLenum targets[] = { GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_1D, GL_TEXTURE_2D_ARRAY,
    GL_TEXTURE_RECTANGLE, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_2D_MULTISAMPLE, GL_TEXTURE_BUFFER };
  for (GLuint name = 1; name < 16384; ++name)
  {
    if (glIsBuffer(name))
    {
      glBindBuffer(GL_COPY_READ_BUFFER, name);
      GLint64 size = 0;
      glGetBufferParameteri64v(GL_COPY_READ_BUFFER, GL_BUFFER_SIZE, &size);
      glBindBuffer(GL_COPY_READ_BUFFER, 0);
      total += size;
    }
    if (glIsRenderbuffer(name))
    {
      GLint w = 0, h = 0, samples = 0, bits = 0, value = 0;
      glBindRenderbuffer(GL_RENDERBUFFER, name);
      glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &w);
      glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_HEIGHT, &h);
      glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples);
      for (GLenum size : { GL_RENDERBUFFER_RED_SIZE, GL_RENDERBUFFER_GREEN_SIZE,
             GL_RENDERBUFFER_BLUE_SIZE, GL_RENDERBUFFER_ALPHA_SIZE, GL_RENDERBUFFER_DEPTH_SIZE,
             GL_RENDERBUFFER_STENCIL_SIZE })
      {
        glGetRenderbufferParameteriv(GL_RENDERBUFFER, size, &value);
        bits += value;
      }
      glBindRenderbuffer(GL_RENDERBUFFER, 0);
      total += static_cast<GLint64>(w) * h * std::max(samples, 1) * bits / 8;
    }
    if (glIsTexture(name))
    {
      // A texture binds only to the target it was created with.
      for (GLenum target : targets)
      {
        glBindTexture(target, name);
        if (glGetError() != GL_NO_ERROR)
        {
          continue;
        }
        if (target != GL_TEXTURE_BUFFER) // a view of a buffer, counted above
        {
          const GLenum query = target == GL_TEXTURE_CUBE_MAP ? GL_TEXTURE_CUBE_MAP_POSITIVE_X : target;
          GLint w = 0, h = 0, d = 0, samples = 0;
          glGetTexLevelParameteriv(query, 0, GL_TEXTURE_WIDTH, &w);
          glGetTexLevelParameteriv(query, 0, GL_TEXTURE_HEIGHT, &h);
          glGetTexLevelParameteriv(query, 0, GL_TEXTURE_DEPTH, &d);
          glGetTexLevelParameteriv(query, 0, GL_TEXTURE_SAMPLES, &samples);
          const GLint64 faces = target == GL_TEXTURE_CUBE_MAP ? 6 : 1;
          total += faces * w * std::max(h, 1) * std::max(d, 1) * std::max(samples, 1) *
            TexelBits(query) / 8;
        }
        glBindTexture(target, 0);
        break;
      }
    }
  }
  return total;
}

struct Scene
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;

  Scene(vtkVolumeMapper* mapper, vtkImageData* image, int width, int height)
  {
    mapper->SetInputData(image);
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0, 1, 1, 1);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(0, 0.0);
    opacity->AddPoint(40, 0.0);
    opacity->AddPoint(90, 0.2);
    opacity->AddPoint(255, 0.8);
    this->Property->SetColor(color);
    this->Property->SetScalarOpacity(opacity);
    this->Property->SetInterpolationTypeToLinear();
    this->Volume->SetMapper(mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Window = bvtest::NewRenderWindow(width, height);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->ResetCamera();
  }

  GLint64 Storage()
  {
    vtkOpenGLRenderWindow::SafeDownCast(this->Window)->MakeCurrent();
    return GLStorageBytes();
  }
};

int failures = 0;
void Check(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok: " : "ERROR: ") << what << "\n";
  failures += ok ? 0 : 1;
}

// What this mapper holds beyond the superclass, as GL reports it.
GLint64 Difference(Scene& ours, Scene& vtks)
{
  ours.Window->Render();
  vtks.Window->Render();
  return ours.Storage() - vtks.Storage();
}
} // namespace

int TestBrickGPUMemory(int, char*[])
{
  bvtest::OutputCapture output;
  // Blobs on 41 x 37 x 29 points (uint8): at brick size 4 a grid of
  // 10 x 9 x 7 bricks, at 8 one of 5 x 5 x 4.
  vtkNew<vtkSparseVolumeSource> source;
  source->SetPhantomToBlobs();
  source->SetNumberOfBlobs(6);
  source->SetSeed(7);
  source->SetDimensions(41, 37, 29);
  source->Update();
  vtkImageData* image = source->GetOutput();

  vtkNew<vtkBrickVertexVolumeMapper> mapper;
  mapper->SetBrickSize(4);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> reference;
  for (vtkOpenGLGPUVolumeRayCastMapper* m : { static_cast<vtkOpenGLGPUVolumeRayCastMapper*>(mapper),
         reference.Get() })
  {
    m->SetAutoAdjustSampleDistances(0);
    m->SetSampleDistance(0.5);
  }
  const int width = 150, height = 110;
  Scene ours(mapper, image, width, height);
  Scene vtks(reference, image, width, height);

  GLint64 gl = Difference(ours, vtks);
  Check(mapper->GetSkippingActive(), std::string("skipping (") + mapper->GetFallbackReason() + ")");
  Check(mapper->GetGPUMemorySize() == gl,
    "brick size 4: counter " + std::to_string(mapper->GetGPUMemorySize()) + " bytes, GL reports " +
      std::to_string(gl) + " more than VTK's mapper");
  const vtkIdType bricks4 = mapper->GetBrickGPUMemorySize();
  int grid[3];
  mapper->GetBrickGrid(grid);
  Check(grid[0] == 10 && grid[1] == 9 && grid[2] == 7 && mapper->GetNumberOfBricks() == 630,
    "brick grid 10 x 9 x 7");
  Check(bricks4 > 0 && bricks4 < mapper->GetGPUMemorySize(), "the brick part is part of the total");
  // The compact layout for 8-bit data: per brick its range (2 bytes, the
  // data's own values), room for its index among the survivors (4) and its
  // occupancy texel (1); nothing else.
  Check(bricks4 == 7 * 630,
    "brick size 4: " + std::to_string(bricks4) + " bytes of brick data, 7 per brick expected (" +
      std::to_string(7 * 630) + ")");
  // The rest: two R32F entry/exit targets on the ray grid and the cull's
  // per-function table (a few KiB), nothing that grows with the bricks.
  const vtkIdType targets = 2 * width * height * 4;
  const vtkIdType rest = mapper->GetGPUMemorySize() - bricks4;
  Check(rest >= targets && rest < targets + 65 * 1024,
    "non-brick part " + std::to_string(rest) + " bytes: the entry/exit targets (" +
      std::to_string(targets) + ") and the cull's table");

  mapper->SetBrickSize(8);
  gl = Difference(ours, vtks);
  const vtkIdType bricks8 = mapper->GetBrickGPUMemorySize();
  Check(mapper->GetGPUMemorySize() == gl,
    "brick size 8: counter " + std::to_string(mapper->GetGPUMemorySize()) + " bytes, GL reports " +
      std::to_string(gl));
  Check(mapper->GetNumberOfBricks() == 100 && bricks8 == 7 * 100 && bricks4 > 5 * bricks8,
    "brick memory grows with the bricks: " + std::to_string(bricks8) + " bytes for 100 bricks, " +
      std::to_string(bricks4) + " for 630");
  // The estimate behind the automatic size's choice of candidates is what
  // the counters count.
  Check(vtkBrickVertexVolumeMapper::EstimateBrickGPUMemory(630, 1, VTK_UNSIGNED_CHAR) == bricks4 &&
      vtkBrickVertexVolumeMapper::EstimateBrickGPUMemory(100, 1, VTK_UNSIGNED_CHAR) == bricks8,
    "EstimateBrickGPUMemory equals the counters (8-bit)");
  // The grids the culler takes: at most 2^24 bricks, within GL's 3D size.
  {
    const int at[3] = { 256, 256, 256 }, over[3] = { 256, 256, 257 }, wide[3] = { 2049, 1, 1 };
    const int deep[3] = { 1, 1, 700 };
    Check(vtkBrickCuller::GridFits(at, 1, 2048) && !vtkBrickCuller::GridFits(over, 1, 2048) &&
        !vtkBrickCuller::GridFits(wide, 1, 2048) && vtkBrickCuller::GridFits(deep, 2, 2048) &&
        !vtkBrickCuller::GridFits(deep, 3, 2048),
      "vtkBrickCuller::GridFits: 2^24 bricks, and the range texture within GL's 3D size");
  }

  // Sample counting adds its counters and per-pixel image.
  mapper->SetSampleCounting(true);
  gl = Difference(ours, vtks);
  Check(mapper->GetLastSampleCount() > 0 && mapper->GetGPUMemorySize() == gl,
    "sample counting: counter " + std::to_string(mapper->GetGPUMemorySize()) + " bytes, GL reports " +
      std::to_string(gl));
  mapper->SetSampleCounting(false);

  // Released: nothing left, in the counter and in GL.
  const GLint64 before = ours.Storage();
  const vtkIdType held = mapper->GetGPUMemorySize();
  ours.Window->MakeCurrent();
  mapper->ReleaseGraphicsResources(ours.Window);
  Check(mapper->GetGPUMemorySize() == 0 && mapper->GetBrickGPUMemorySize() == 0,
    "0 bytes after ReleaseGraphicsResources()");
  Check(before - ours.Storage() >= held,
    "GL freed at least the " + std::to_string(held) + " bytes counted (" +
      std::to_string(before - ours.Storage()) + " with the superclass's)");

  // And back after the next frame.
  gl = Difference(ours, vtks);
  Check(mapper->GetGPUMemorySize() == gl && mapper->GetBrickGPUMemorySize() == bricks8,
    "after release and a new frame: counter " + std::to_string(mapper->GetGPUMemorySize()) +
      " bytes, GL reports " + std::to_string(gl));

  // 16-bit data: 4 bytes of range per brick, 9 in all, and the counter still
  // equal to what GL reports.
  {
    vtkNew<vtkImageCast> cast;
    cast->SetInputData(image);
    cast->SetOutputScalarTypeToUnsignedShort();
    cast->Update();
    mapper->SetInputData(cast->GetOutput());
    reference->SetInputData(cast->GetOutput());
    mapper->SetBrickSize(4);
    gl = Difference(ours, vtks);
    Check(mapper->GetSkippingActive() && mapper->GetBrickGPUMemorySize() == 9 * 630 &&
        mapper->GetGPUMemorySize() == gl &&
        vtkBrickVertexVolumeMapper::EstimateBrickGPUMemory(630, 1, VTK_UNSIGNED_SHORT) == 9 * 630,
      "16-bit data: " + std::to_string(mapper->GetBrickGPUMemorySize()) +
        " bytes of brick data (9 per brick expected), counter " +
        std::to_string(mapper->GetGPUMemorySize()) + " bytes, GL reports " + std::to_string(gl));
  }

  for (const std::string& m : output.Unexpected({}))
  {
    Check(false, "unexpected VTK output: " + m);
  }
  return failures ? 1 : 0;
}
