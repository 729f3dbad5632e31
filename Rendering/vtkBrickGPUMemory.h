/**
 * The bytes of GL storage one of the mapper's parts holds, recorded where it
 * allocates and releases each buffer and texture (the sizes it hands to GL),
 * so that the mapper reports what it allocated, not an estimate
 * (vtkBrickVertexVolumeMapper::GetGPUMemorySize()). Each allocation is either
 * brick data (grows with the number of bricks) or other (e.g. the entry/exit
 * targets, which grow with the ray grid). Texture buffer views are not counted: their storage is the
 * buffer's, which is. Header-only; not wrapped.
 */
#ifndef vtkBrickGPUMemory_h
#define vtkBrickGPUMemory_h

#include "vtkIndent.h"
#include "vtkTextureObject.h"
#include "vtkType.h"
#include "vtk_glew.h"

#include <algorithm>
#include <map>
#include <ostream>
#include <string>

#ifndef __VTK_WRAP__
class vtkBrickGPUMemory
{
public:
  enum Part
  {
    BRICKS = 0, // grows with the number of bricks
    OTHER = 1   // the rest: grows with the ray grid, or with neither
  };

  /// Bytes per texel of the internal formats the module allocates (0 for
  /// others, which it does not use).
  static vtkIdType BytesPerTexel(unsigned int internalFormat)
  {
    switch (internalFormat)
    {
      case GL_R8:
      case GL_R8UI:
        return 1;
      case GL_RG8:
      case GL_RG8UI:
        return 2;
      case GL_RG16:
      case GL_RG16UI:
      case GL_R32F:
      case GL_R32UI:
        return 4;
      case GL_RG32F:
        return 8;
      case GL_RGBA32F:
        return 16;
      default:
        return 0;
    }
  }

  /// Level-0 storage of an allocated texture (0 if it holds none).
  static vtkIdType TextureBytes(vtkTextureObject* texture)
  {
    if (!texture || !texture->GetHandle() || texture->GetTarget() == GL_TEXTURE_BUFFER)
    {
      return 0;
    }
    const vtkIdType texels = static_cast<vtkIdType>(texture->GetWidth()) *
      std::max(texture->GetHeight(), 1u) * std::max(texture->GetDepth(), 1u);
    return texels * BytesPerTexel(texture->GetInternalFormat(VTK_VOID, 1, false));
  }

  /// The storage of `name` is now `bytes` (0 forgets it).
  void Set(const std::string& name, Part part, vtkIdType bytes)
  {
    if (bytes > 0)
    {
      this->Items[name] = { part, bytes };
    }
    else
    {
      this->Items.erase(name);
    }
  }
  void Release(const std::string& name) { this->Items.erase(name); }
  void ReleaseAll() { this->Items.clear(); }

  vtkIdType GetTotal() const
  {
    vtkIdType total = 0;
    for (const auto& item : this->Items)
    {
      total += item.second.second;
    }
    return total;
  }
  vtkIdType GetTotal(Part part) const
  {
    vtkIdType total = 0;
    for (const auto& item : this->Items)
    {
      total += item.second.first == part ? item.second.second : 0;
    }
    return total;
  }

  void Print(std::ostream& os, vtkIndent indent) const
  {
    for (const auto& item : this->Items)
    {
      os << indent << item.first << ": " << item.second.second << " bytes"
         << (item.second.first == BRICKS ? " (bricks)" : "") << "\n";
    }
  }

private:
  std::map<std::string, std::pair<Part, vtkIdType>> Items;
};
#endif // __VTK_WRAP__

#endif
