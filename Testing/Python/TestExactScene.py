"""Scene features, each equal to VTK's ray caster, skipping where it is exact
and falling back (with its reason) where it is not: cropping, several
clipping planes, opaque geometry through the volume, translucent geometry
with depth peeling, two volumes in one renderer, AutoAdjustSampleDistances
with a pinned reduction factor, volume transforms (scaled, rotated, mirrored),
a direction matrix, anisotropic and negative spacing, data far from the
origin (1e6; 1e4, 1e6 and 1e7 with a camera inside, near plane close), cell data, binary masks, partitioned volumes, FinalColorWindow/
Level, UseClippedVoxelIntensity, ComputeNormalFromOpacity; and the
fallbacks: depth peeling of volumes, negative spacing, label-map masks,
rectilinear grids, volumetric scattering, RenderToImage (with
ClampDepthToBackface) and UseDepthPass. (Cameras inside
the volume and a visible brick, parallel projection, ImageSampleDistance > 1
and jittering are in TestBrickVertexEquality.)"""
import numpy as np
import vtk  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPlane, vtkRectilinearGrid
from vtkmodules.vtkCommonMath import vtkMatrix3x3
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkVolume
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import bvscenes
import bvtest

image = bvscenes.phantom()
values = vtk_to_numpy(image.GetPointData().GetScalars())


def copy_image(origin=None, spacing=None, direction=None):
    out = vtkImageData()
    out.DeepCopy(image)
    if origin is not None:
        out.SetOrigin(*origin)
    if spacing is not None:
        out.SetSpacing(*spacing)
    if direction is not None:
        m = vtkMatrix3x3()
        m.DeepCopy(direction)
        out.SetDirectionMatrix(m)
    return out


def scene(data=None, opacity="ramp", **kwargs):
    return lambda: bvscenes.EqualityScene(data if data is not None else image, opacity=opacity,
                                          camera=kwargs.pop("camera", "outside"), size=(200, 200),
                                          **kwargs)


def cropping(mapper, scene):
    mapper.SetCropping(1)
    mapper.SetCroppingRegionPlanes(20, 100, 30, 110, 10, 80)
    mapper.SetCroppingRegionFlagsToCross()


def clipping(mapper, scene):
    for origin, normal in (((64, 64, 40), (1, 0.3, 0)), ((0, 40, 0), (0, 1, 0.1)),
                           ((0, 0, 70), (0.2, 0, -1))):
        plane = vtkPlane()
        plane.SetOrigin(*origin)
        plane.SetNormal(*normal)
        mapper.AddClippingPlane(plane)


def sphere_actor(scene, opacity=1.0):
    if getattr(scene, "sphere", None):
        return
    source = vtkSphereSource()
    source.SetCenter(60, 70, 45)
    source.SetRadius(22)
    source.SetThetaResolution(40)
    source.SetPhiResolution(40)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.2, 0.8, 0.4)
    actor.GetProperty().SetOpacity(opacity)
    scene.renderer.AddActor(actor)
    scene.sphere = actor


def opaque_geometry(mapper, scene):
    sphere_actor(scene)


def depth_peeling(for_volumes):
    def setup(mapper, scene):
        sphere_actor(scene, opacity=0.4)
        scene.renderer.SetUseDepthPeeling(1)
        scene.renderer.SetUseDepthPeelingForVolumes(for_volumes)
        scene.renderer.SetMaximumNumberOfPeels(4)
        scene.renderer.SetOcclusionRatio(0.0)
    return setup


def second_volume(mapper, scene):
    # Each scene's second volume gets a mapper of the same class as the first.
    other = mapper.NewInstance()
    scene.configure(other)
    volume = vtkVolume()
    volume.SetMapper(other)
    volume.SetProperty(scene.property)
    volume.SetPosition(140, 20, -30)
    if getattr(scene, "second", None):
        scene.renderer.RemoveVolume(scene.second)
    scene.renderer.AddVolume(volume)
    scene.renderer.ResetCamera()
    scene.second = volume
    scene.second_mapper = other


def auto_adjust(mapper, scene):
    mapper.SetAutoAdjustSampleDistances(1)
    mapper.SetMinimumImageSampleDistance(2.0)
    mapper.SetMaximumImageSampleDistance(2.0)


def transform(scale=None, rotate=None):
    def setup(mapper, scene):
        if scale:
            scene.volume.SetScale(*scale)
        if rotate:
            scene.volume.SetOrientation(*rotate)
        scene.volume.SetOrigin(64, 64, 48)
        scene.renderer.ResetCamera()
    return setup


def binary_mask():
    mask = vtkImageData()
    mask.CopyStructure(image)
    z, y, x = np.mgrid[0:96, 0:128, 0:128]
    m = ((x < 80) | (z > 50)).astype(np.uint8) * 255
    mask.GetPointData().SetScalars(numpy_to_vtk(m.ravel(), deep=1))
    return mask


MASK = binary_mask()


def mask(kind):
    def setup(mapper, scene):
        mapper.SetMaskInput(MASK)
        if kind == "binary":
            mapper.SetMaskTypeToBinary()
        else:
            mapper.SetMaskTypeToLabelMap()
            scene.property.SetLabelScalarOpacity(255, bvscenes.opacity_function(
                bvscenes.OPACITIES["interior"]))
    return setup


def partitions(mapper, scene):
    mapper.SetPartitions(2, 2, 1)


def final_color(mapper, scene):
    mapper.SetFinalColorWindow(0.6)
    mapper.SetFinalColorLevel(0.35)


def clipped_voxel_intensity(mapper, scene):
    clipping(mapper, scene)
    scene.property.SetUseClippedVoxelIntensity(1)
    scene.property.SetClippedVoxelIntensity(200.0)


def normal_from_opacity(mapper, scene):
    mapper.SetComputeNormalFromOpacity(1)


def scattering(mapper, scene):
    mapper.SetVolumetricScatteringBlending(1.0)


def render_to_image(mapper, scene):
    mapper.RenderToImageOn()
    mapper.SetClampDepthToBackface(1)


def near_plane(fraction):
    """The camera's near plane at `fraction` of the volume's diagonal (as
    ResetCameraClippingRange puts it for a camera inside the volume)."""
    def setup(mapper, scene):
        b = scene.image.GetBounds()
        diagonal = float(np.linalg.norm([b[2 * i + 1] - b[2 * i] for i in range(3)]))
        scene.renderer.GetActiveCamera().SetClippingRange(fraction * diagonal, 4.0 * diagonal)
    return setup


def depth_pass(mapper, scene):
    mapper.UseDepthPassOn()
    mapper.GetDepthPassContourValues().SetValue(0, 150)


def cell_data():
    out = vtkImageData()
    out.SetDimensions(129, 129, 97)
    out.GetCellData().SetScalars(image.GetPointData().GetScalars())
    return out


def rectilinear():
    grid = vtkRectilinearGrid()
    grid.SetDimensions(128, 128, 96)
    for axis, n in enumerate((128, 128, 96)):
        coords = numpy_to_vtk(np.cumsum(np.linspace(0.8, 1.2, n)).astype(np.float64), deep=1)
        (grid.SetXCoordinates, grid.SetYCoordinates, grid.SetZCoordinates)[axis](coords)
    grid.GetPointData().SetScalars(image.GetPointData().GetScalars())
    return grid


ROTATION = [0.8660254, -0.5, 0.0, 0.5, 0.8660254, 0.0, 0.0, 0.0, 1.0]
bvscenes.run_cases([
    ("Scene-cropping", scene(), {"setup": cropping}),
    ("Scene-clipping-planes", scene(), {"setup": clipping}),
    ("Scene-opaque-geometry", scene(), {"setup": opaque_geometry}),
    ("Scene-depth-peeling", scene(), {"setup": depth_peeling(False)}),
    ("Scene-depth-peeling-volumes", scene(),
     {"setup": depth_peeling(True), "reason": "depth peeling of volumes"}),
    ("Scene-two-volumes", scene(), {"setup": second_volume}),
    ("Scene-auto-adjust", scene(), {"setup": auto_adjust, "frames": 3}),
    ("Scene-scaled", scene(), {"setup": transform(scale=(1.0, 1.6, 0.7))}),
    ("Scene-rotated", scene(), {"setup": transform(rotate=(20, 35, -10))}),
    ("Scene-mirrored", scene(), {"setup": transform(scale=(-1.0, 1.0, 1.0))}),
    ("Scene-direction-matrix", scene(copy_image(direction=ROTATION)), {}),
    ("Scene-anisotropic-spacing", scene(copy_image(spacing=(0.7, 1.0, 2.5))), {}),
    ("Scene-negative-spacing", scene(copy_image(spacing=(-1.0, 1.0, 1.0))),
     {"reason": "negative spacing"}),
    ("Scene-far-origin", scene(copy_image(origin=(1e6, 1e6, 1e6))), {}),
    # A camera inside, its near plane a fifth of a voxel away: VTK's ray
    # directions (start minus eye, rounded) stray by voxels across the
    # volume far from the origin; the bricks grow to cover that (10^4, 10^6:
    # every pixel identical; 10^6 left 0.2 % of them 1-2/255 off before), and
    # 10^7 from it nothing could be skipped exactly.
    ("Scene-far-origin-inside", scene(copy_image(origin=(1e4, 1e4, 1e4)), camera="inside"),
     {"setup": near_plane(1e-3), "identical": True}),
    ("Scene-farther-origin-inside", scene(copy_image(origin=(1e6, 1e6, 1e6)), camera="inside"),
     {"setup": near_plane(1e-3), "identical": True}),
    ("Scene-farthest-origin-inside", scene(copy_image(origin=(1e7, 1e7, 1e7)), camera="inside"),
     {"setup": near_plane(1e-3), "reason": "imprecisely", "min_covered": 0}),
    ("Scene-cell-data", scene(cell_data()), {}),
    ("Scene-binary-mask", scene(), {"setup": mask("binary")}),
    ("Scene-partitions", scene(), {"setup": partitions}),
    ("Scene-final-color-window", scene(), {"setup": final_color}),
    ("Scene-clipped-voxel-intensity", scene(shade=True), {"setup": clipped_voxel_intensity}),
    ("Scene-normal-from-opacity", scene(shade=True), {"setup": normal_from_opacity}),
    ("Scene-label-map-mask", scene(), {"setup": mask("label"), "reason": "label-map"}),
    ("Scene-rectilinear-grid", scene(rectilinear()), {"reason": "not vtkImageData"}),
    ("Scene-scattering", scene(), {"setup": scattering, "reason": "scattering"}),
    ("Scene-render-to-image", scene(), {"setup": render_to_image, "reason": "RenderToImage",
                                        "min_covered": 0}),
    ("Scene-depth-pass", scene(), {"setup": depth_pass, "reason": "UseDepthPass"}),
])
