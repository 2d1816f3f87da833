#!/usr/bin/env python3
"""The peer side by side: VTK's GPU ray caster against Dovetail, in one run.

Renders a Dovetail scene (one volume from an InVesalius .inv3 project, STL
meshes) with VTK 9's vtkOpenGLGPUVolumeRayCastMapper and dual depth peeling
for volumes, at several sample distances, and measures each image against
Dovetail's exact reference; runs `dovetail sweep` on the same scene for our
rows (slice counts, with and without pre-integration and its substeps; the
first sweep of a size writes the exact reference with --images, the later
ones reuse it with --reference-image). Per size the two sides alternate,
`--rounds` times (ours, VTK, ours, VTK), and each setting's time is the
median of its frames pooled over the rounds; the load average is sampled
throughout and quoted per side.

Writes, in --out:
- peer.csv: every row of both renderers (the sweep's error columns, each
  round's median, the Pareto front of each renderer per size);
- peer_ratios.csv and peer_ratios.md: at each VTK row's RMSE, Dovetail's time
  on its Pareto front (log-log interpolation, bench/peer_ratios.py) and the
  ratio VTK ms / Dovetail ms; the converse for each of our rows; a summary
  against --target (3x);
- peer.png: time against RMSE, a curve per method; peer_images_WxH.png: VTK's
  finest image, the exact reference and ours pre-integrated at
  --preview-slices, with the errors times 8.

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
- The exact reference: the sweep's (steps of 1/8 of the smallest voxel,
  refined where the transfer function is steep), independent of the slices.

Usage (from the repository root, after ./run build and the samples):
  /usr/bin/python3 bench/vtk_peer.py sample_data/scenes/prosthesis_fit.json --out out/peer
"""
import argparse
import csv
import json
import os
import plistlib
import shutil
import statistics
import subprocess
import sys
import tarfile
import threading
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
sys.path.insert(0, HERE)
from peer_figures import plot, side_by_side  # noqa: E402
from peer_ratios import at_equal_error, frame_rate_ratio, markdown, summary  # noqa: E402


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


class LoadSampler:
    """The 1-minute load average every few seconds while the run lasts, marked
    by phase, so each side's load can be quoted."""

    def __init__(self, every_s=5.0):
        self.samples = []  # (phase, load)
        self.phase = "start"
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, args=(every_s,), daemon=True)
        self.sample()
        self._thread.start()

    def sample(self):
        self.samples.append((self.phase, os.getloadavg()[0]))

    def _run(self, every_s):
        while not self._stop.wait(every_s):
            self.sample()

    def enter(self, phase):
        self.phase = phase
        self.sample()

    def stop(self):
        self._stop.set()
        self._thread.join()
        self.sample()

    def text(self, phase=None):
        loads = sorted(load for p, load in self.samples if phase is None or p == phase)
        if not loads:
            return "not sampled"
        return f"{loads[0]:.1f} to {loads[-1]:.1f} (median {statistics.median(loads):.1f}, {len(loads)} samples)"


def our_setting(row):
    label = f"{row['slices']} slices"
    return label + (f", pre-int. x{row['substeps']}" if row.get("preintegration") == "on" else "")


def run_sweep(arguments, side, first_round, images, json_path):
    """One `dovetail sweep` of our settings at one size: the first round traces
    the exact reference and writes the images, the later ones reuse it."""
    command = [arguments.dovetail, "sweep", arguments.scene, "--size", str(side), "--msaa", "1",
               "--slices", arguments.slices, "--preintegration", arguments.preintegration,
               "--frames", str(arguments.frames), "--warmup", str(arguments.warmup),
               "--json", json_path]
    if "on" in arguments.preintegration.split(","):
        command += ["--substeps", arguments.substeps]
    if first_round:
        command += ["--images", images]
    else:
        command += ["--reference-image", os.path.join(images, f"reference_exact_{side}x{side}.pfm")]
    print("vtk_peer.py: " + " ".join(command), flush=True)
    done = subprocess.run(command, capture_output=True, text=True)
    print(done.stdout, end="", flush=True)
    if done.returncode != 0:
        fail(f"dovetail sweep exited with {done.returncode}:\n{done.stderr}")
    with open(json_path) as handle:
        rows = json.load(handle)
    found = [line.split("GL_RENDERER", 1)[1].strip() for line in done.stdout.splitlines() if "GL_RENDERER" in line]
    return rows, found[0] if found else "unknown"


def run_vtk(scene, side, distances, arguments, reference):
    """VTK at every sample distance: {distance: (frame times, image, metrics)}."""
    scene.set_size(side, side)
    measured = {}
    for distance in distances:
        for _ in range(arguments.warmup):
            scene.render(distance)
        times = [scene.render(distance) for _ in range(arguments.frames)]
        image = scene.image()
        metrics = error_metrics(image, reference)
        measured[distance] = (times, image, metrics)
        print(f"vtk {side}x{side}, sample distance {distance:g} mm: {statistics.median(times):.1f} ms, "
              f"RMSE {metrics['rmse']:.4g}, max {255 * metrics['max_error']:.1f}/255, "
              f"> 4/255 {100 * metrics['share_over_4']:.1f}%", flush=True)
    return measured


def pooled_row(renderer, method, setting, label, side, rounds, metrics):
    """One setting over every round: the median of all timed frames pooled,
    and each round's median (how much the load moved between rounds)."""
    frames = [t for times in rounds for t in times]
    return {"renderer": renderer, "method": method, "setting": setting, "label": label, "width": side,
            "height": side, "rounds": len(rounds), "frames": len(frames), "median_ms": statistics.median(frames),
            "min_ms": min(frames), "max_ms": max(frames),
            "round_medians_ms": " ".join(f"{statistics.median(times):.1f}" for times in rounds), **metrics}


def mark_fronts(rows):
    for row in rows:
        row["pareto"] = not any(
            o["renderer"] == row["renderer"] and o["width"] == row["width"] and o["median_ms"] <= row["median_ms"]
            and o["rmse"] <= row["rmse"] and (o["median_ms"] < row["median_ms"] or o["rmse"] < row["rmse"])
            for o in rows)


def preview_image(images, side, slices, substeps):
    """Our image at `slices` (pre-integrated with `substeps` ramps, or plain
    with None) from the sweep's images, whatever the scene's order."""
    tag = f"_preintegrated{substeps}" if substeps else ""
    names = [n for n in os.listdir(images) if n.startswith(f"{side}x{side}_s{slices}_msaa1_")
             and n.endswith(f"{tag}.pfm") and (substeps or "_preintegrated" not in n)]
    return read_pfm(os.path.join(images, sorted(names)[0])) if names else None


def write_csv(path, rows, columns):
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=columns, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)


def machine_text():
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as handle:
            model = next(line.split(":", 1)[1].strip() for line in handle if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"{model}, {os.cpu_count()} cores"


def main():
    started = time.perf_counter()
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scene")
    parser.add_argument("--out", required=True, help="folder for the CSVs, the tables, the plot and the images")
    parser.add_argument("--sizes", default="300,512", help="square image sides")
    parser.add_argument("--distances", default="8,4,2,1,0.5,0.25",
                        help="VTK sample distances in mm (8: a VTK row at our coarse end too)")
    parser.add_argument("--slices", default="16,32,64,128,256", help="Dovetail slice counts")
    parser.add_argument("--preintegration", default="off,on", help="Dovetail with and without pre-integration")
    parser.add_argument("--substeps", default="2,8", help="ramps per share with pre-integration")
    parser.add_argument("--frames", type=int, default=4, help="timed frames per setting and round")
    parser.add_argument("--warmup", type=int, default=1, help="untimed frames before them, each round")
    parser.add_argument("--rounds", type=int, default=2,
                        help="each side measured this many times per size, alternately (ours, VTK, ours, VTK)")
    parser.add_argument("--preview-slices", type=int, default=32, help="our slice count shown beside VTK's")
    parser.add_argument("--target", type=float, default=3.0, help="the frame-rate ratio the summary counts")
    parser.add_argument("--box", choices=["faces", "centres"], default="faces",
                        help="VTK's volume ends at the outer voxel centres (its own) or at our box's faces")
    parser.add_argument("--dovetail", default=os.path.join(ROOT, "build", "app", "dovetail"))
    arguments = parser.parse_args()
    sizes = parse_list(arguments.sizes, int)
    distances = parse_list(arguments.distances, float)
    slices = parse_list(arguments.slices, int)
    if not sizes or not distances or not slices or arguments.frames < 1 or arguments.rounds < 1:
        fail("--sizes, --distances and --slices need an item each, --frames and --rounds at least 1")
    if not os.access(arguments.dovetail, os.X_OK):
        fail(f"{arguments.dovetail}: no dovetail executable (./run build)")
    os.makedirs(arguments.out, exist_ok=True)
    images = os.path.join(arguments.out, "images")
    load = LoadSampler()

    server = start_display()
    scene = None
    rows, previews, renderers = [], {}, {}
    try:
        scene = VtkScene(arguments.scene, arguments.dovetail, arguments.box)
        scene.window.Render()
        capabilities = scene.window.ReportCapabilities().split("\n")
        renderers["vtk"] = next((line.split(":", 1)[1].strip() for line in capabilities
                                 if "OpenGL renderer string" in line), "unknown")
        print("vtk_peer.py: VTK " + renderers["vtk"], flush=True)
        for side in sizes:
            ours, theirs = [], []  # per round
            for round_index in range(arguments.rounds):
                load.enter("dovetail")
                json_path = os.path.join(arguments.out, f"dovetail_{side}_round{round_index + 1}.json")
                swept, renderers["dovetail"] = run_sweep(arguments, side, round_index == 0, images, json_path)
                ours.append(swept)
                load.enter("vtk")
                if round_index == 0:
                    reference = read_pfm(os.path.join(images, f"reference_exact_{side}x{side}.pfm"))
                theirs.append(run_vtk(scene, side, distances, arguments, reference))
            load.enter("between")
            for distance in distances:
                metrics = theirs[0][distance][2]
                for later in theirs[1:]:  # the same image each round, or the rounds drew different things
                    if abs(later[distance][2]["rmse"] - metrics["rmse"]) > 1e-9:
                        print(f"vtk_peer.py: warning: VTK's RMSE at {distance:g} mm differs between rounds", flush=True)
                rows.append(pooled_row("vtk", "VTK", f"{distance:g} mm", f"{distance:g} mm", side,
                                       [measured[distance][0] for measured in theirs],
                                       {k: metrics[k] for k in ("rmse", "max_error", "share_over_1", "share_over_4")}))
            for index, first in enumerate(ours[0]):
                same = [swept[index] for swept in ours]
                if any(s["method"] != first["method"] or s["slices"] != first["slices"] for s in same):
                    fail("the sweep's rounds list different settings")
                rows.append(pooled_row("dovetail", first["method"], our_setting(first), str(first["slices"]), side,
                                       [s["frame_ms"] for s in same],
                                       {k: first[k] for k in ("rmse", "max_error", "share_over_1", "share_over_4")}))
            finest = min(distances)
            substeps = max(parse_list(arguments.substeps, int)) if "on" in arguments.preintegration else None
            previews[side] = (theirs[0][finest][1], finest, reference,
                              preview_image(images, side, arguments.preview_slices, None),
                              preview_image(images, side, arguments.preview_slices, substeps), substeps)
    finally:
        if scene:  # the window goes before its X server does
            scene.window.Finalize()
            del scene
        if server:
            server.terminate()
            server.wait()
        load.stop()

    mark_fronts(rows)
    columns = ["renderer", "method", "setting", "width", "height", "rounds", "frames", "median_ms", "min_ms",
               "max_ms", "round_medians_ms", "rmse", "max_error", "share_over_1", "share_over_4", "pareto"]
    write_csv(os.path.join(arguments.out, "peer.csv"), rows, columns)
    plot(rows, os.path.join(arguments.out, "peer.png"),
         f"{os.path.basename(arguments.scene)}: frame time against RMSE (exact reference)")
    for side, (vtk_image, finest, reference, plain, preintegrated, substeps) in previews.items():
        pictures, errors = [(f"VTK, {finest:g} mm", vtk_image), ("Dovetail exact reference", reference)], \
            [("VTK", vtk_image)]
        if plain is not None:
            errors.append((f"Dovetail {arguments.preview_slices} slices", plain))
        if preintegrated is not None:
            label = f"Dovetail {arguments.preview_slices} slices, pre-int. x{substeps}"
            pictures.append((label, preintegrated))
            errors.append((label, preintegrated))
        side_by_side(pictures, errors, reference, os.path.join(arguments.out, f"peer_images_{side}x{side}.png"))

    at_vtk = at_equal_error(rows, "vtk", "dovetail")
    at_ours = at_equal_error(rows, "dovetail", "vtk")
    for entry in at_vtk + at_ours:
        entry["frame_rate_ratio"], entry["ratio_bound"] = frame_rate_ratio(entry)
    write_csv(os.path.join(arguments.out, "peer_ratios.csv"), at_vtk + at_ours,
              ["renderer", "setting", "width", "height", "median_ms", "rmse", "other", "other_kind", "other_ms",
               "other_between", "frame_rate_ratio", "ratio_bound"])
    minutes = (time.perf_counter() - started) / 60.0
    preamble = [
        f"`{' '.join(['/usr/bin/python3', os.path.relpath(sys.argv[0])] + sys.argv[1:])}`, "
        f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {minutes:.1f} minutes.",
        f"Machine: {machine_text()}; Dovetail on {renderers.get('dovetail')}, VTK on {renderers.get('vtk')}.",
        f"{arguments.rounds} rounds per size, alternately (Dovetail's sweep, then VTK's distances); "
        f"{arguments.warmup} warm-up and {arguments.frames} timed frames per setting and round; "
        f"times are medians of the {arguments.rounds * arguments.frames} frames pooled.",
        f"Load average (1 min): during Dovetail's sweeps {load.text('dovetail')}; during VTK's {load.text('vtk')}.",
    ]
    with open(os.path.join(arguments.out, "peer_ratios.md"), "w") as handle:
        handle.write(markdown(at_vtk, at_ours, preamble, arguments.target))
    print()
    for line in summary(at_vtk, arguments.target):
        print("vtk_peer.py: " + line)
    print(f"vtk_peer.py: {minutes:.1f} minutes; load {load.text()}; in {arguments.out}: peer.csv, peer_ratios.csv, "
          "peer_ratios.md, peer.png, peer_images_*.png", flush=True)


if __name__ == "__main__":
    main()
