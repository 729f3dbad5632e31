// Soak: 1,000 opacity edits with a render after each (128^2 window, 64^3
// blobs). Every edit re-culls exactly once; resident memory is flat over the
// last 500 edits (Theil-Sen slope, the median of the pairwise slopes between
// edits with the same program variants compiled, at most 1 KiB per edit: a
// steady leak moves it, a single jump of the allocator's arena, which a
// loaded machine makes more likely, does not, and neither does a compile);
// the GL objects alive in the context (buffers, textures, vertex arrays,
// programs, shaders, queries, framebuffers, transform feedbacks) are the same
// at edit 100 and edit 1,000 (programs and shaders may grow only with the
// program variants the automatic choice compiled after edit 100); and the
// last image equals VTK's mapper's.
#include "bvTestRendering.h"

#include "vtkBrickVertexVolumeMapper.h"
#include "vtkSparseVolumeSource.h"

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtk_glew.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
double ResidentBytes()
{
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return static_cast<double>(resident) * sysconf(_SC_PAGESIZE);
}

// Live object names of each kind among the first 8192 names.
std::map<std::string, int> LiveGLObjects()
{
  const std::pair<const char*, GLboolean (*)(GLuint)> kinds[] = {
    { "buffers", [](GLuint n) { return glIsBuffer(n); } },
    { "textures", [](GLuint n) { return glIsTexture(n); } },
    { "vertex arrays", [](GLuint n) { return glIsVertexArray(n); } },
    { "programs", [](GLuint n) { return glIsProgram(n); } },
    { "shaders", [](GLuint n) { return glIsShader(n); } },
    { "queries", [](GLuint n) { return glIsQuery(n); } },
    { "framebuffers", [](GLuint n) { return glIsFramebuffer(n); } },
    { "transform feedbacks", [](GLuint n) { return glIsTransformFeedback(n); } },
  };
  std::map<std::string, int> counts;
  for (const auto& kind : kinds)
  {
    int n = 0;
    for (GLuint name = 1; name < 8192; ++name)
    {
      n += kind.second(name) ? 1 : 0;
    }
    counts[kind.first] = n;
  }
  return counts;
}

void SetBand(vtkPiecewiseFunction* f, double centre)
{
  f->RemoveAllPoints();
  f->AddPoint(0, 0.0);
  f->AddPoint(centre - 12, 0.0);
  f->AddPoint(centre, 0.5);
  f->AddPoint(centre + 12, 0.0);
  f->AddPoint(255, 0.0);
}
} // namespace

int TestBrickVertexSoak(int, char*[])
{
  vtkNew<vtkSparseVolumeSource> source;
  source->SetPhantomToBlobs();
  source->SetDimensions(64, 64, 64);
  vtkNew<vtkBrickVertexVolumeMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->SetAutoAdjustSampleDistances(0);
  vtkNew<vtkPiecewiseFunction> opacity;
  SetBand(opacity, 180);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0.2, 0.3, 1.0);
  color->AddRGBPoint(255, 1.0, 0.8, 0.3);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->ResetCamera();
  auto window = bvtest::NewRenderWindow(128, 128);
  window->AddRenderer(renderer);
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  window->Render();

  const int edits = 1000;
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> rss;
  std::vector<int> variantsAt; // per sample of rss: the program variants compiled by then
  std::map<std::string, int> objectsAt100;
  int variantsAt100 = 0;
  std::set<int> sizesUsed;
  int leapingFrames = 0;
  for (int edit = 1; edit <= edits; ++edit)
  {
    SetBand(opacity, 150 + 80 * (0.5 + 0.5 * std::sin(edit * 0.37)));
    window->Render();
    sizesUsed.insert(mapper->GetBrickSize());
    leapingFrames += mapper->GetInteriorLeapingActive() ? 1 : 0;
    if (edit == 100)
    {
      gl->MakeCurrent();
      objectsAt100 = LiveGLObjects();
      variantsAt100 = mapper->GetNumberOfShaderVariants();
    }
    if (edit > edits / 2)
    {
      rss.push_back(ResidentBytes());
      variantsAt.push_back(mapper->GetNumberOfShaderVariants());
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  gl->MakeCurrent();
  const auto objectsAt1000 = LiveGLObjects();

  // Theil-Sen slope of resident memory over the last half, from the pairs of
  // edits between which no program variant was compiled: a compile (llvmpipe
  // keeps the JIT code of each variant, megabytes) is a step bounded by the
  // number of variants, not a leak, and a step in the middle of the window
  // would move the median of the pairwise slopes.
  std::vector<double> slopes;
  slopes.reserve(rss.size() * rss.size() / 2);
  for (size_t i = 0; i < rss.size(); ++i)
  {
    for (size_t j = i + 1; j < rss.size(); ++j)
    {
      if (variantsAt[j] == variantsAt[i])
      {
        slopes.push_back((rss[j] - rss[i]) / static_cast<double>(j - i));
      }
    }
  }
  std::nth_element(slopes.begin(), slopes.begin() + slopes.size() / 2, slopes.end());
  const double slope = slopes.empty() ? 0.0 : slopes[slopes.size() / 2];
  const double growth = rss.back() - rss.front();
  std::cout << edits << " edits in " << seconds << " s (" << 1000.0 * seconds / edits
            << " ms per edit and render); culls " << mapper->GetCullCount()
            << "; resident memory " << rss.back() / 1048576.0 << " MiB, slope over the last "
            << rss.size() << " edits " << slope << " bytes per edit (grew by " << growth / 1024.0
            << " KiB); brick sizes used";
  for (int size : sizesUsed)
  {
    std::cout << " " << size;
  }
  std::cout << ", leaping in " << leapingFrames << " frames\n";
  int failures = 0;
  if (mapper->GetCullCount() != edits + 1)
  {
    std::cerr << "ERROR: " << mapper->GetCullCount() << " culls for " << edits << " edits\n";
    ++failures;
  }
  // Under AddressSanitizer (./run asan) freed memory sits in its quarantine,
  // so resident memory grows regardless; LeakSanitizer checks leaks there.
  const char* asan = std::getenv("BRICKVERTEX_UNDER_ASAN");
  // Growth only: memory handed back (spare bricks dropped after an
  // exploration, the allocator trimming) is no leak.
  if (slope > 1024.0 && !(asan && std::string(asan) == "1"))
  {
    std::cerr << "ERROR: resident memory grows by " << slope << " bytes per edit\n";
    ++failures;
  }
  // The automatic choice (fitted to this machine's frame times) may pick a
  // configuration whose program variant it had not compiled by edit 100: VTK
  // keeps one program (a vertex and a fragment shader) per variant, so those
  // two may grow by that many, and nothing else may grow at all.
  const int newVariants = mapper->GetNumberOfShaderVariants() - variantsAt100;
  std::cout << "  shader variants: " << variantsAt100 << " at edit 100, " << variantsAt.front()
            << " at edit " << edits / 2 + 1 << ", " << mapper->GetNumberOfShaderVariants()
            << " at edit " << edits << "\n";
  for (const auto& kind : objectsAt1000)
  {
    std::cout << "  live " << kind.first << ": " << objectsAt100.at(kind.first) << " at edit 100, "
              << kind.second << " at edit " << edits << "\n";
    const int allowed = kind.first == "programs" ? newVariants
      : kind.first == "shaders"                  ? 2 * newVariants
                                                 : 0;
    const int grown = kind.second - objectsAt100.at(kind.first);
    if (grown < 0 || grown > allowed)
    {
      std::cerr << "ERROR: the number of live " << kind.first << " changed\n";
      ++failures;
    }
  }
  if (!mapper->GetSkippingActive())
  {
    std::cerr << "ERROR: skipping not active: " << mapper->GetFallbackReason() << "\n";
    ++failures;
  }

  // The last frame equals VTK's.
  const bvtest::Image ours = bvtest::Capture(window);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> reference;
  reference->SetInputConnection(source->GetOutputPort());
  reference->SetAutoAdjustSampleDistances(0);
  volume->SetMapper(reference);
  window->Render();
  const bvtest::Comparison c = bvtest::Compare(ours, bvtest::Capture(window));
  std::cout << "last frame vs VTK: " << c.Summary() << "\n";
  failures += c.Passed ? 0 : 1;
  return failures ? 1 : 0;
}
