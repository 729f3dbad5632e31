#include "vtkBrickSampleCounter.h"

#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedIntArray.h"
#include "vtk_glew.h"

vtkStandardNewMacro(vtkBrickSampleCounter);

//------------------------------------------------------------------------------
vtkBrickSampleCounter::vtkBrickSampleCounter() = default;

//------------------------------------------------------------------------------
vtkBrickSampleCounter::~vtkBrickSampleCounter()
{
  if (this->Context)
  {
    this->ReleaseGraphicsResources(this->ContextWindow);
  }
}

//------------------------------------------------------------------------------
bool vtkBrickSampleCounter::Begin(vtkOpenGLRenderWindow* window, int width, int height)
{
  if (this->Context && this->Context != window)
  {
    this->ReleaseGraphicsResources(this->Context);
    window->MakeCurrent();
  }
  this->Context = window;
  this->ContextWindow = window;
  vtkOpenGLClearErrorMacro();
  if (!this->CounterBuffer)
  {
    glGenBuffers(1, &this->CounterBuffer);
    glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->CounterBuffer);
    glBufferData(GL_ATOMIC_COUNTER_BUFFER, 3 * sizeof(GLuint), nullptr, GL_DYNAMIC_READ);
    glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, 0);
    this->Memory.Set("sample counters", vtkBrickGPUMemory::OTHER, 3 * sizeof(GLuint));
  }
  if (!this->PerPixel || static_cast<int>(this->PerPixel->GetWidth()) != width ||
    static_cast<int>(this->PerPixel->GetHeight()) != height)
  {
    if (this->PerPixel)
    {
      this->PerPixel->ReleaseGraphicsResources(window);
    }
    this->PerPixel = vtkSmartPointer<vtkTextureObject>::New();
    this->PerPixel->SetContext(window);
    this->PerPixel->SetInternalFormat(GL_R32UI);
    this->PerPixel->SetFormat(GL_RED_INTEGER);
    this->PerPixel->SetDataType(GL_UNSIGNED_INT);
    this->PerPixel->SetMinificationFilter(vtkTextureObject::Nearest);
    this->PerPixel->SetMagnificationFilter(vtkTextureObject::Nearest);
    if (!this->PerPixel->Allocate2D(width, height, 1, VTK_UNSIGNED_INT))
    {
      vtkErrorMacro("Cannot allocate the per-pixel sample counts.");
      return false;
    }
    this->PerPixel->Deactivate();
    this->Memory.Set(
      "samples per pixel", vtkBrickGPUMemory::OTHER, vtkBrickGPUMemory::TextureBytes(this->PerPixel));
  }
  const GLuint zeros[3] = { 0, 0, 0 };
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->CounterBuffer);
  glBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(zeros), zeros);
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, 0);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, this->CounterBuffer);
  const GLuint zero = 0;
  glClearTexImage(this->PerPixel->GetHandle(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  glBindImageTexture(0, this->PerPixel->GetHandle(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  vtkOpenGLCheckErrorMacro("failed to set up the sample counters");
  return true;
}

//------------------------------------------------------------------------------
void vtkBrickSampleCounter::End()
{
  if (!this->Context || !this->CounterBuffer)
  {
    return;
  }
  glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, 0);
  glMemoryBarrier(GL_ATOMIC_COUNTER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  GLuint counts[3] = { 0, 0, 0 };
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, this->CounterBuffer);
  glGetBufferSubData(GL_ATOMIC_COUNTER_BUFFER, 0, sizeof(counts), counts);
  glBindBuffer(GL_ATOMIC_COUNTER_BUFFER, 0);
  this->SamplesTaken = counts[0];
  this->NonEmptySamples = counts[1];
  this->InVisibleBrickSamples = counts[2];
}

//------------------------------------------------------------------------------
void vtkBrickSampleCounter::Invalidate()
{
  this->SamplesTaken = this->NonEmptySamples = this->InVisibleBrickSamples = -1;
}

//------------------------------------------------------------------------------
bool vtkBrickSampleCounter::GetSamplesPerPixel(vtkImageData* output)
{
  if (!output || !this->PerPixel || !this->Context || this->SamplesTaken < 0)
  {
    return false;
  }
  this->Context->MakeCurrent();
  const int w = this->PerPixel->GetWidth(), h = this->PerPixel->GetHeight();
  vtkNew<vtkUnsignedIntArray> counts;
  counts->SetName("SamplesTaken");
  counts->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  this->PerPixel->Activate();
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, counts->GetPointer(0));
  this->PerPixel->Deactivate();
  output->SetDimensions(w, h, 1);
  output->GetPointData()->SetScalars(counts);
  return true;
}

//------------------------------------------------------------------------------
void vtkBrickSampleCounter::ReleaseGraphicsResources(vtkWindow* window)
{
  if (window && window != this->ContextWindow)
  {
    return; // nothing of ours lives in that window's context
  }
  // (No window: the context is gone; forget the names.)
  if (window)
  {
    static_cast<vtkOpenGLRenderWindow*>(window)->MakeCurrent();
    if (this->CounterBuffer)
    {
      glDeleteBuffers(1, &this->CounterBuffer);
    }
    if (this->PerPixel)
    {
      this->PerPixel->ReleaseGraphicsResources(window);
    }
  }
  this->Memory.ReleaseAll();
  this->CounterBuffer = 0;
  this->PerPixel = nullptr;
  this->Context = nullptr;
  this->ContextWindow = nullptr;
}

//------------------------------------------------------------------------------
void vtkBrickSampleCounter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SamplesTaken: " << this->SamplesTaken << "\n";
  os << indent << "NonEmptySamples: " << this->NonEmptySamples << "\n";
  os << indent << "InVisibleBrickSamples: " << this->InVisibleBrickSamples << "\n";
}
