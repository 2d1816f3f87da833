#!/usr/bin/env python3
"""The peer side by side: VTK's GPU ray caster against Dovetail, in one run.

Renders a Dovetail scene (one volume from an InVesalius .inv3 project, STL
meshes) with VTK 9's vtkOpenGLGPUVolumeRayCastMapper and dual depth peeling
for volumes, at several sample distances, and measures each image against
Dovetail's exact reference; runs `dovetail sweep` on the same scene for our
rows (and the references, which the sweep writes with --images). Writes one
CSV (both renderers' rows, the sweep's columns), a plot (median frame time
against RMSE, log axes, one curve per renderer and size) and, per size, VTK's
finest image beside Dovetail's exact reference (vtk_vs_exact_WxH.png).

OPTIONAL dependency: Debian's python3-vtk9 (and python3-matplotlib, numpy).
Without vtk the script says so and exits with 0. VTK on Debian draws through
GLX only: without $DISPLAY the script starts Xvfb (Mesa llvmpipe, like
Dovetail's OSMesa) for the run.

Conventions matched (docs/scene-format.md):
- Our volume's box reaches half a voxel beyond the outer voxel centres, and
  sampling clamps at the edge (docs/scene-format.md); VTK's image data ends at
  the outer centres. `--box faces` (the default) pads the data by one
  edge-replicated voxel on each side and crops it (the mapper's cropping
  planes) to our box: trilinear samples between an edge voxel and its copy
  are the clamped value, as ours. `--box centres` gives VTK its own extent.
  Either way a residual remains along the box's faces (the teeth cut by the
  lowest slice, the head rest at the side): see docs/performance.md.
- The transfer function's points become VTK's colour and scalar-opacity
  functions (piecewise linear, constant beyond the ends, as ours); the scalar
  opacity unit distance is the scene's unit_distance (opacity of a layer that
  thick, corrected for the step as ours: 1 - (1 - a)^(step / unit)).
- Lit meshes: ambient 0.3 + diffuse 0.7 with a headlight and two-sided
  lighting, flat, no specular: rgb (0.3 + 0.7 |n . l|). Ours uses the direction
  to the eye per fragment, VTK the camera's direction (a small difference off
  the image centre).
- Camera: eye, center, up, vertical fov; image size; background.
- Images: both linear RGB (no gamma). VTK's framebuffer has 8 bits a channel
  (rounding alone gives an RMSE of about 1/255/sqrt(12) = 0.0011), ours are
  compared as floats, as `dovetail sweep` does.

Usage (from the repository root, after ./run build and the samples):
  /usr/bin/python3 bench/vtk_peer.py sample_data/scenes/prosthesis_fit.json --out out/peer
"""
import argparse
import csv
import json
import math
import os
import plistlib
import shutil
import statistics
import subprocess
import sys
import tarfile
import time

import numpy as np

try:
    import vtkmodules.vtkInteractionStyle  # noqa: F401  (object factories)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401  (the volume mapper's factory)
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
    from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
    from vtkmodules.vtkCommonTransforms import vtkTransform
    from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
    from vtkmodules.vtkIOGeometry import vtkSTLReader
    from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkLight, vtkPolyDataMapper,
                                             vtkRenderer, vtkRenderWindow, vtkVolume, vtkVolumeProperty)
    from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
except ImportError as error:
    print(f"vtk_peer.py: VTK is not installed ({error}); it is optional: apt-get install python3-vtk9. "
          "Nothing was measured.")
    sys.exit(0)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def fail(message):
    sys.exit(f"vtk_peer.py: {message}")


# --- the scene ---------------------------------------------------------------

def read_inv3(path):
    """The matrix of an InVesalius project: numpy array (z, y, x)."""
    with tarfile.open(path, "r:gz") as archive:
        members = {os.path.basename(m.name): m for m in archive.getmembers()}
        main = plistlib.loads(archive.extractfile(members["main.plist"]).read())
        matrix = main["matrix"]
        data = archive.extractfile(members[matrix["filename"]]).read()
    return np.frombuffer(data, dtype=np.dtype(matrix["dtype"]).newbyteorder("<")).reshape(matrix["shape"])


def transform_matrix(spec):
    """A scene transform (docs/scene-format.md) as a 4x4 numpy matrix."""
    if spec is None:
        return np.identity(4)
    if isinstance(spec, list):
        return np.array(spec, dtype=float).reshape(4, 4)
    t = vtkTransform()
    t.PostMultiply()  # each call applies after the ones before: scale, Rx, Ry, Rz, translate
    t.Scale(*spec.get("scale", [1, 1, 1]))
    rx, ry, rz = spec.get("rotate_deg", [0, 0, 0])
    t.RotateX(rx)
    t.RotateY(ry)
    t.RotateZ(rz)
    t.Translate(*spec.get("translate", [0, 0, 0]))
    m = t.GetMatrix()
    return np.array([[m.GetElement(r, c) for c in range(4)] for r in range(4)])


def vtk_transform(matrix):
    t = vtkTransform()
    t.SetMatrix(list(matrix.flatten()))
    return t


def volume_actor(volume, scene_folder, dovetail, box_mode):
    path = os.path.normpath(os.path.join(scene_folder, volume["file"]))
    if not path.endswith(".inv3"):
        fail(f"{path}: only InVesalius .inv3 volumes are read here")
    info = json.loads(subprocess.run([dovetail, "info", path], check=True, capture_output=True, text=True).stdout)
    matrix = read_inv3(path)  # (z, y, x)
    dims = np.array(info["dims"])
    spacing = np.array(info["spacing"], dtype=float)
    direction = np.array(info["direction"], dtype=float)
    origin = np.array(info["origin"], dtype=float)
    if not np.allclose(np.abs(direction), np.identity(3)):
        fail(f"{path}: only axis-aligned directions are handled, got {direction.tolist()}")
    if list(matrix.shape[::-1]) != dims.tolist():
        fail(f"{path}: matrix {matrix.shape} is not dims {dims.tolist()} (z, y, x)")
    # Our voxel (i, j, k) sits at origin + direction (index * spacing), inside the
    # box [0, dims * spacing]; an axis running against its direction is flipped
    # so that VTK's index runs with the world axis from the box's low end.
    data = matrix
    for axis in range(3):
        if direction[axis, axis] < 0:
            data = np.flip(data, axis=2 - axis)
        expected = 0.5 * spacing[axis] if direction[axis, axis] > 0 else (dims[axis] - 0.5) * spacing[axis]
        if abs(origin[axis] - expected) > 1e-3 * spacing[axis]:
            fail(f"{path}: origin {origin.tolist()} is not the box layout docs/medical-data.md gives")
    faces = box_mode == "faces"
    if faces:
        data = np.pad(data, 1, mode="edge")  # one edge voxel more each side, cropped below
    image = vtkImageData()
    image.SetDimensions(*(dims + (2 if faces else 0)).tolist())
    image.SetSpacing(*spacing.tolist())
    image.SetOrigin(*((-0.5 if faces else 0.5) * spacing).tolist())
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(data).ravel(), deep=True)
    image.GetPointData().SetScalars(array)

    mapper = vtkOpenGLGPUVolumeRayCastMapper()
    mapper.SetInputData(image)
    mapper.SetAutoAdjustSampleDistances(False)
    if faces:
        mapper.SetCropping(True)
        box = dims * spacing
        mapper.SetCroppingRegionPlanes(0, box[0], 0, box[1], 0, box[2])
        mapper.SetCroppingRegionFlagsToSubVolume()

    function = volume["transfer_function"]
    colour, opacity = vtkColorTransferFunction(), vtkPiecewiseFunction()
    colour.SetColorSpaceToRGB()
    for scalar, r, g, b, a in function["points"]:
        colour.AddRGBPoint(scalar, r, g, b)
        opacity.AddPoint(scalar, a)
    prop = vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(function.get("unit_distance", 1.0))
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    actor = vtkVolume()
    actor.SetMapper(mapper)
    actor.SetProperty(prop)
    if "transform" in volume:
        actor.SetUserTransform(vtk_transform(transform_matrix(volume["transform"])))
    return actor, mapper


def mesh_actor(mesh, scene_folder):
    if "file" not in mesh or not mesh["file"].lower().endswith(".stl"):
        fail(f"mesh {mesh.get('name')}: only STL files are read here")
    reader = vtkSTLReader()
    reader.SetFileName(os.path.normpath(os.path.join(scene_folder, mesh["file"])))
    placed = vtkTransformPolyDataFilter()
    placed.SetInputConnection(reader.GetOutputPort())
    placed.SetTransform(vtk_transform(transform_matrix(mesh.get("transform"))))
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(placed.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    r, g, b, a = mesh.get("color", [1, 1, 1, 1])
    prop = actor.GetProperty()
    prop.SetColor(r, g, b)
    prop.SetOpacity(a)
    prop.SetInterpolationToFlat()
    prop.SetSpecular(0.0)
    if mesh.get("lit", True):
        prop.SetAmbient(0.3)
        prop.SetDiffuse(0.7)
    else:
        prop.SetLighting(False)
    return actor


class VtkScene:
    def __init__(self, scene_path, dovetail, box_mode="faces"):
        with open(scene_path) as handle:
            scene = json.load(handle)
        folder = os.path.dirname(os.path.abspath(scene_path))
        if len(scene.get("volumes", [])) != 1:
            fail(f"{scene_path}: one volume expected")
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(*scene.get("background", [0, 0, 0]))
        self.renderer.AutomaticLightCreationOff()
        light = vtkLight()
        light.SetLightTypeToHeadlight()
        self.renderer.AddLight(light)
        self.renderer.TwoSidedLightingOn()
        volume, self.mapper = volume_actor(scene["volumes"][0], folder, dovetail, box_mode)
        self.renderer.AddVolume(volume)
        for mesh in scene.get("meshes", []):
            self.renderer.AddActor(mesh_actor(mesh, folder))
        # Dual depth peeling, volumes included: translucent meshes inside the volume.
        self.renderer.SetUseDepthPeeling(True)
        self.renderer.SetUseDepthPeelingForVolumes(True)
        self.renderer.SetMaximumNumberOfPeels(16)
        self.renderer.SetOcclusionRatio(0.0)
        camera = scene["camera"]
        if "fov_deg" not in camera and "ortho_height" in camera:
            fail("orthographic cameras are not handled here")
        vtk_camera = self.renderer.GetActiveCamera()
        vtk_camera.SetPosition(*camera["eye"])
        vtk_camera.SetFocalPoint(*camera["center"])
        vtk_camera.SetViewUp(*camera.get("up", [0, 1, 0]))
        vtk_camera.SetViewAngle(camera.get("fov_deg", 45))  # vertical, as ours
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(True)
        self.window.SetMultiSamples(0)
        self.window.SetAlphaBitPlanes(True)
        self.window.AddRenderer(self.renderer)

    def set_size(self, width, height):
        self.window.SetSize(width, height)
        self.renderer.ResetCameraClippingRange()

    def render(self, sample_distance):
        self.mapper.SetSampleDistance(sample_distance)
        start = time.perf_counter()
        self.window.Render()
        self.window.WaitForCompletion()  # glFinish: as our frame time ends
        return 1000.0 * (time.perf_counter() - start)

    def image(self):
        width, height = self.window.GetSize()
        pixels = vtkUnsignedCharArray()
        self.window.GetPixelData(0, 0, width - 1, height - 1, 0, pixels, 0)  # back buffer, rows bottom up
        rgb = numpy_support.vtk_to_numpy(pixels).reshape(height, width, 3)
        return rgb.astype(np.float64) / 255.0


# --- images and metrics (render/error_metrics.h) -----------------------------

def read_pfm(path):
    with open(path, "rb") as handle:
        magic = handle.readline().strip()
        width, height = map(int, handle.readline().split())
        scale = float(handle.readline())
        data = np.frombuffer(handle.read(), dtype="<f4" if scale < 0 else ">f4")
    if magic != b"PF":
        fail(f"{path}: not a colour PFM")
    return data.reshape(height, width, 3).astype(np.float64)  # rows bottom up, as VTK's


def error_metrics(image, reference):
    difference = np.abs(image - reference)
    per_pixel = difference.max(axis=2)
    return {"rmse": float(np.sqrt(np.mean(difference ** 2))), "max_error": float(per_pixel.max()),
            "share_over_1": float(np.mean(per_pixel > 1.0 / 255.0)),
            "share_over_4": float(np.mean(per_pixel > 4.0 / 255.0))}


def write_side_by_side(left, right, path, labels):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure, axes = plt.subplots(1, 3, figsize=(15, 5.4))
    difference = np.abs(left - right).max(axis=2)
    for axis, picture, label in zip(axes, [left, right, None], labels + ["|VTK - exact| (x8)"]):
        shown = np.clip(difference * 8, 0, 1) if picture is None else np.clip(picture, 0, 1)
        axis.imshow(shown[::-1], cmap="gray" if picture is None else None, interpolation="nearest")
        axis.set_title(label)
        axis.axis("off")
    figure.tight_layout()
    figure.savefig(path, dpi=80)
    plt.close(figure)


def plot(rows, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    sizes = sorted({(int(r["width"]), int(r["height"])) for r in rows}, key=lambda s: s[0] * s[1])
    figure, axes = plt.subplots(1, len(sizes), figsize=(6.4 * len(sizes), 5.2), squeeze=False)
    for axis, size in zip(axes[0], sizes):
        for renderer, marker in (("vtk", "s"), ("dovetail", "o")):
            points = sorted((float(r["median_ms"]), float(r["rmse"]), r["setting"]) for r in rows
                            if r["renderer"] == renderer and (int(r["width"]), int(r["height"])) == size)
            if not points:
                continue
            axis.plot([p[0] for p in points], [p[1] for p in points], marker=marker,
                      label="VTK GPU ray caster + dual depth peeling" if renderer == "vtk" else "Dovetail (slab)")
            for ms, rmse, setting in points:
                axis.annotate(setting, (ms, rmse), textcoords="offset points", xytext=(4, 4), fontsize=7)
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel("median frame time (ms)")
        axis.set_ylabel("RMSE against the exact reference (linear RGB, 0..1)")
        axis.set_title(f"{size[0]}x{size[1]}")
        axis.grid(True, which="both", alpha=0.3)
        axis.legend(fontsize=8)
    figure.suptitle(title)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


# --- the run -----------------------------------------------------------------

def start_display():
    """Xvfb on a free display when there is none; returns the process or None."""
    if os.environ.get("DISPLAY"):
        return None
    if not shutil.which("Xvfb"):
        fail("no $DISPLAY and no Xvfb (Debian's VTK draws through GLX)")
    read_end, write_end = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0", "1280x1024x24", "-nolisten",
                               "tcp"], pass_fds=(write_end,), stderr=subprocess.DEVNULL)
    os.close(write_end)
    with os.fdopen(read_end) as handle:
        number = handle.readline().strip()
    if not number:
        fail("Xvfb did not start")
    os.environ["DISPLAY"] = ":" + number
    return server


def parse_list(text, kind):
    return [kind(item) for item in text.split(",") if item]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scene")
    parser.add_argument("--out", required=True, help="folder for the CSV, the plot and the side-by-side images")
    parser.add_argument("--sizes", default="300,512", help="square image sides")
    parser.add_argument("--distances", default="4,2,1,0.5,0.25", help="VTK sample distances in mm")
    parser.add_argument("--slices", default="32,64,128,256,512", help="Dovetail slice counts")
    parser.add_argument("--frames", type=int, default=10, help="timed frames per setting (median)")
    parser.add_argument("--warmup", type=int, default=3)
    parser.add_argument("--box", choices=["faces", "centres"], default="faces",
                        help="VTK's volume ends at the outer voxel centres (its own) or at our box's faces")
    parser.add_argument("--dovetail", default=os.path.join(ROOT, "build", "app", "dovetail"))
    arguments = parser.parse_args()
    sizes = parse_list(arguments.sizes, int)
    distances = parse_list(arguments.distances, float)
    if not os.access(arguments.dovetail, os.X_OK):
        fail(f"{arguments.dovetail}: no dovetail executable (./run build)")
    os.makedirs(arguments.out, exist_ok=True)
    images = os.path.join(arguments.out, "images")
    sweep_csv = os.path.join(arguments.out, "dovetail_sweep.csv")

    # Ours first: the sweep's rows and, with --images, the exact references (MSAA 1).
    size_list = ",".join(str(s) for s in sizes)
    command = [arguments.dovetail, "sweep", arguments.scene, "--size", size_list, "--slices", arguments.slices,
               "--msaa", "1", "--frames", str(arguments.frames), "--warmup", str(arguments.warmup),
               "--csv", sweep_csv, "--images", images]
    print("vtk_peer.py: " + " ".join(command), flush=True)
    subprocess.run(command, check=True)
    with open(sweep_csv, newline="") as handle:
        ours = list(csv.DictReader(handle))

    server = start_display()
    scene = None
    try:
        scene = VtkScene(arguments.scene, arguments.dovetail, arguments.box)
        scene.window.Render()
        print("vtk_peer.py: VTK " + scene.window.ReportCapabilities().split("\n")[1].strip(), flush=True)
        rows = []
        for side in sizes:
            reference = read_pfm(os.path.join(images, f"reference_exact_{side}x{side}.pfm"))
            scene.set_size(side, side)
            finest = None
            for distance in distances:
                for _ in range(arguments.warmup):
                    scene.render(distance)
                times = [scene.render(distance) for _ in range(arguments.frames)]
                image = scene.image()
                metrics = error_metrics(image, reference)
                rows.append({"renderer": "vtk", "setting": f"{distance:g} mm", "width": side, "height": side,
                             "frames": arguments.frames, "median_ms": statistics.median(times),
                             "min_ms": min(times), "max_ms": max(times), **metrics})
                print(f"vtk {side}x{side}, sample distance {distance:g} mm: {statistics.median(times):.1f} ms, "
                      f"RMSE {metrics['rmse']:.4g}, max {255 * metrics['max_error']:.1f}/255, "
                      f"> 4/255 {100 * metrics['share_over_4']:.1f}%", flush=True)
                if finest is None or distance < finest[0]:
                    finest = (distance, image)
            write_side_by_side(finest[1], reference, os.path.join(arguments.out, f"vtk_vs_exact_{side}x{side}.png"),
                               [f"VTK, {finest[0]:g} mm", "Dovetail exact reference"])
    finally:
        if scene:  # the window goes before its X server does
            scene.window.Finalize()
            del scene
        if server:
            server.terminate()
            server.wait()

    for row in ours:
        rows.append({"renderer": "dovetail", "setting": f"{row['slices']} slices", "width": int(row["width"]),
                     "height": int(row["height"]), "frames": int(row["frames"]), "median_ms": float(row["median_ms"]),
                     "min_ms": float(row["min_ms"]), "max_ms": float(row["max_ms"]), "rmse": float(row["rmse"]),
                     "max_error": float(row["max_error"]), "share_over_1": float(row["share_over_1"]),
                     "share_over_4": float(row["share_over_4"])})
    columns = ["renderer", "setting", "width", "height", "frames", "median_ms", "min_ms", "max_ms", "rmse",
               "max_error", "share_over_1", "share_over_4"]
    with open(os.path.join(arguments.out, "peer.csv"), "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)
    plot(rows, os.path.join(arguments.out, "peer.png"),
         f"{os.path.basename(arguments.scene)}: frame time against RMSE (exact reference)")
    # At equal RMSE: our time interpolated (log-log) on our curve at each VTK row's RMSE.
    print("\nat VTK's RMSE, Dovetail's time by log-log interpolation on its curve:")
    for side in sizes:
        curve = sorted((r["rmse"], r["median_ms"]) for r in rows if r["renderer"] == "dovetail" and r["width"] == side)
        for row in (r for r in rows if r["renderer"] == "vtk" and r["width"] == side):
            ours_ms = interpolate(curve, row["rmse"])
            ratio = "outside our range" if ours_ms is None else f"Dovetail {ours_ms:.1f} ms: {row['median_ms'] / ours_ms:.2f}x VTK's frame rate"
            print(f"  {side}x{side} VTK {row['setting']}: RMSE {row['rmse']:.4g} in {row['median_ms']:.1f} ms; {ratio}")
    print(f"vtk_peer.py: {os.path.join(arguments.out, 'peer.csv')}, peer.png, vtk_vs_exact_*.png")


def interpolate(curve, rmse):
    """Time at `rmse` on a curve of (rmse, ms) points, log-log, or None outside it."""
    for (e0, t0), (e1, t1) in zip(curve, curve[1:]):
        if e0 <= rmse <= e1 and e0 > 0 and e1 > e0:
            w = (math.log(rmse) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return math.exp(math.log(t0) + w * (math.log(t1) - math.log(t0)))
    return None


if __name__ == "__main__":
    main()
