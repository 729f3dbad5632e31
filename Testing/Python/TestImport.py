"""The Python package imports from /usr/bin/python3 after VTK, and its classes
are wrapped VTK classes."""
import vtk  # noqa: F401
import brickvertex

import bvtest

bvtest.check(hasattr(brickvertex, "__version__"), "brickvertex has no __version__")
builder = brickvertex.vtkBrickRangeBuilder()
bvtest.check(builder.IsA("vtkObject"), "vtkBrickRangeBuilder is not a vtkObject")
print("brickvertex %s from %s" % (brickvertex.__version__, brickvertex.__file__))
