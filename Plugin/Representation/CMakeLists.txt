# BrickVertex::BrickVertexRepresentations: what ParaView needs beyond the VTK
# module -- the representation (server side), its statistics gatherer and the
# server-manager proxy that reads them (client side), and their XML.
set(classes
  vtkBrickVertexVolumeRepresentation
  vtkPVBrickVertexInformation
  vtkSMBrickVertexRepresentationProxy)

vtk_module_add_module(BrickVertex::BrickVertexRepresentations
  FORCE_STATIC # built into the plugin library, as ParaView's examples do
  CLASSES ${classes})
vtk_module_compile_options(BrickVertex::BrickVertexRepresentations
  PRIVATE ${BRICKVERTEX_WARNING_FLAGS})

paraview_add_server_manager_xmls(
  XMLS BrickVertexRepresentation.xml)
