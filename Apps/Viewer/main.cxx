// brickvertex-viewer: see ViewerOptions::Usage() (--help) and README, "Viewer".
#include "Viewer.h"
#include "ViewerOptions.h"

#include <iostream>

int main(int argc, char* argv[])
{
  bvviewer::ViewerOptions options;
  std::string error;
  if (!options.Parse(argc, argv, error))
  {
    std::cerr << "brickvertex-viewer: " << error << "\n";
    return 2;
  }
  if (options.Help)
  {
    std::cout << bvviewer::ViewerOptions::Usage();
    return 0;
  }
  bvviewer::Viewer viewer(options);
  return viewer.Run();
}
