// Creates the installed mapper and prints what it is: the module's headers,
// library and its VTK dependencies were all found through find_package.
#include "vtkBrickVertexVolumeMapper.h"

#include <vtkNew.h>

#include <iostream>

int main()
{
  vtkNew<vtkBrickVertexVolumeMapper> mapper;
  mapper->SetBrickSize(16);
  const bool ok = mapper->IsA("vtkOpenGLGPUVolumeRayCastMapper") && mapper->GetBrickSize() == 16 &&
    mapper->GetEmptySpaceSkipping();
  std::cout << mapper->GetClassName() << " brick size " << mapper->GetBrickSize()
            << (ok ? " ok" : " WRONG") << "\n";
  return ok ? 0 : 1;
}
