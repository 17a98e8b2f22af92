# blender_check.py: keyframe's glTF asset as Blender imports it, against the scenes.
#
#   blender -b --factory-startup --python-exit-code 1 -P tests/blender/blender_check.py -- \
#       ASSET.glb|.gltf FRAMEPREFIX [--fps N] [--tolerance E]
#
# Imports ASSET with Blender's own glTF importer (io_scene_gltf2, default options but
# the shading, see below) into an empty scene whose frame rate is the run's, and, at
# every frame i of the scenes FRAMEPREFIX<digits>.pov, evaluates the world matrices of
# the imported `object` and `camera` and compares them with the frame's KF_Transform,
# KF_Camera_Location, KF_Camera_Look_At and KF_Camera_Sky; then the camera's lens
# against the asset's yfov and the first frame's KF_Camera_Angle. Prints
#   blender_check: N frames, object and camera within E of the scenes
# and exits 0, or prints each mismatch and exits 1 (with --python-exit-code 1, an
# exception does too). Exits 77 when the importer cannot run here (no numpy).
#
# Axes. POV-Ray is left-handed, y up; glTF right-handed, y up; Blender right-handed,
# z up. keyframe writes POV-Ray's (x, y, z) as glTF's (x, y, -z) (the mirror
# diag(1, 1, -1)); Blender's importer, by default (+Y up), takes glTF's (x, y, z) to
# Blender's (x, -z, y). Together POV-Ray's (x, y, z) is Blender's (x, z, y): the
# permutation P swapping y and z, its own inverse. So
#   the object: a point v of the template's object is P v in the imported mesh, and the
#     object's world matrix is P R P with the translation P t (R, t from KF_Transform:
#     its first three triples are the images of x, y and z, R's columns);
#   the camera: POV-Ray builds right = sky x d and up = d x right (d the unit view
#     direction, look_at - location); a Blender camera looks down its local -z with +y
#     up and +x right, so its world matrix has the columns P right, P up, -P d and the
#     translation P location.
# The check verifies the mesh's part of this on the glider itself (the fin along
# POV-Ray's +y is along Blender's +z, the green wing on +z along +y, the triangles
# still wound outwards) before it uses it.
#
# Time. glTF time 0 is the first frame; Blender 3.4's importer puts a key at glTF time t
# on frame t * scene.render.fps (ignoring fps_base), from frame 0; the check also
# accepts frame 1, the scene's usual first frame, should another version start there.
# The offset is read from the imported keys (their first frame: every channel starts
# at glTF time 0) and must be 0 or 1; frame i is evaluated at
# offset + (KF_Time_i - KF_Time_0) * scene.render.fps (an integer for an integer --fps). A rate that is not a whole number is set as round(1000 fps) with
# fps_base 1000, and the check notes that the importer's keys then play 1000 times
# too slowly in Blender (the poses are still checked where it put them).
#
# Tolerance: E (default 1e-4) relative: rotation parts (unitless) within E, positions
# within E times the scene's extent (the largest coordinate of any object or camera
# position, at least 1). Blender holds floats (32 bits) as glTF does.
#
# Blender 3.4.1 as Debian 12 packages it: its importer needs numpy (python3-numpy,
# which the blender package does not depend on), and its default shading ("Use Normal
# Data") fails on numpy 1.24 (np.bool, removed there: glTF-Blender-IO issue 1844, fixed
# in 3.5), so this imports with import_shading="FLAT", which leaves that code out and
# changes nothing checked here. Blender does not import KHR_animation_pointer: the
# importer skips a channel without a node, so the camera keeps the asset's first-frame
# yfov; this says how far the frames' lens moves from it.
import json
import math
import os
import re
import struct
import sys

try:
    import bpy
    from mathutils import Matrix, Vector
except ImportError:
    print("blender_check: run this inside Blender: blender -b -P blender_check.py -- ...")
    sys.exit(2)


def fail_usage(message):
    print("blender_check: error: " + message)
    sys.exit(2)


def parse_arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    positional, fps, tolerance = [], None, 1e-4
    i = 0
    while i < len(argv):
        if argv[i] in ("--fps", "--tolerance"):
            if i + 1 == len(argv):
                fail_usage(argv[i] + " needs a value")
            value = float(argv[i + 1])
            if argv[i] == "--fps":
                fps = value
            else:
                tolerance = value
            i += 2
        else:
            positional.append(argv[i])
            i += 1
    if len(positional) != 2:
        fail_usage("usage: blender -b -P blender_check.py -- ASSET FRAMEPREFIX [--fps N] [--tolerance E]")
    return positional[0], positional[1], fps, tolerance


# The scenes.

DECLARE = re.compile(r"^#declare\s+(\w+)\s*=\s*(.*?);?\s*$")
NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def numbers(text):
    return [float(n) for n in NUMBER.findall(text)]


def read_frame(path):
    declared, aspect = {}, None
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = DECLARE.match(line.strip())
            if m:
                declared[m.group(1)] = m.group(2)
            m = re.match(r"^\s*right\s+x\s*\*\s*(\S+)\s*$", line)
            if m:
                aspect = float(m.group(1))
    frame = {"path": path}
    for name, count in (("KF_Time", 1), ("KF_Transform", 12), ("KF_Camera_Location", 3),
                        ("KF_Camera_Look_At", 3), ("KF_Camera_Sky", 3), ("KF_Camera_Angle", 1)):
        if name not in declared:
            raise SystemExit("blender_check: error: %s declares no %s" % (path, name))
        values = numbers(declared[name])
        if len(values) != count:
            raise SystemExit("blender_check: error: %s: %s has %d numbers, not %d" % (path, name, len(values), count))
        frame[name] = values[0] if count == 1 else values
    if aspect is None:
        raise SystemExit("blender_check: error: %s has no 'right x * ASPECT' line" % path)
    frame["aspect"] = aspect
    return frame


def read_frames(prefix):
    directory, base = os.path.split(prefix)
    directory = directory or "."
    pattern = re.compile(re.escape(base) + r"(\d+)\.pov$")
    found = sorted((int(m.group(1)), name) for name in os.listdir(directory)
                   for m in [pattern.match(name)] if m)
    if not found:
        raise SystemExit("blender_check: error: no frames %s<digits>.pov" % prefix)
    if [n for n, _ in found] != list(range(len(found))):
        raise SystemExit("blender_check: error: the frames %s<digits>.pov are not numbered 0 to %d" % (prefix, len(found) - 1))
    return [read_frame(os.path.join(directory, name)) for _, name in found]


# The asset's JSON (for its yfov, aspect ratio and animation pointer channels).

def read_gltf_json(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] == b"glTF":
        length, kind = struct.unpack_from("<II", data, 12)
        if kind != 0x4E4F534A:
            raise SystemExit("blender_check: error: %s: the first chunk is not JSON" % path)
        return json.loads(data[20:20 + length].decode("utf-8"))
    return json.loads(data.decode("utf-8"))


# POV-Ray's axes to Blender's (see the top): P swaps y and z.

def to_blender(v):
    return Vector((v[0], v[2], v[1]))


P = Matrix(((1, 0, 0), (0, 0, 1), (0, 1, 0)))


def expected_object(frame):
    m = frame["KF_Transform"]
    # Columns: the images of x, y and z.
    r = Matrix(((m[0], m[3], m[6]), (m[1], m[4], m[7]), (m[2], m[5], m[8])))
    world = (P @ r @ P).to_4x4()
    world.translation = to_blender(m[9:12])
    return world


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def unit(a):
    n = math.sqrt(sum(c * c for c in a))
    return tuple(c / n for c in a)


def expected_camera(frame):
    location, look_at, sky = frame["KF_Camera_Location"], frame["KF_Camera_Look_At"], frame["KF_Camera_Sky"]
    d = unit(tuple(a - b for a, b in zip(look_at, location)))
    right = unit(cross(sky, d))
    up = cross(d, right)
    x, y, z = to_blender(right), to_blender(up), -to_blender(d)
    world = Matrix(((x[0], y[0], z[0]), (x[1], y[1], z[1]), (x[2], y[2], z[2]))).to_4x4()
    world.translation = to_blender(location)
    return world


def vertical_fov(frame):
    # KF_Camera_Angle is POV-Ray's angle: the horizontal field of view, in degrees,
    # of an image `aspect` times as wide as high.
    return 2 * math.atan(math.tan(math.radians(frame["KF_Camera_Angle"]) / 2) / frame["aspect"])


def blender_vertical_fov(camera, aspect):
    # The vertical field of view Blender renders at this aspect ratio.
    fit = camera.sensor_fit
    if fit == "AUTO":
        fit = "HORIZONTAL" if aspect >= 1 else "VERTICAL"
    if fit == "VERTICAL":
        return camera.angle_y
    return 2 * math.atan(math.tan(camera.angle_x / 2) / aspect)


def main():
    asset, prefix, fps, tolerance = parse_arguments()
    frames = read_frames(prefix)
    t0 = frames[0]["KF_Time"]
    if fps is None:
        fps = 30.0 if len(frames) == 1 else round((len(frames) - 1) / (frames[-1]["KF_Time"] - t0), 6)
    gltf = read_gltf_json(asset)

    try:
        import numpy  # noqa: F401  (the importer's)
    except ImportError:
        print("blender_check: Blender's glTF importer needs numpy (python3-numpy), missing here: skipped")
        sys.exit(77)

    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    # The run's frame rate, before the import (the importer reads it).
    if abs(fps - round(fps)) < 1e-9:
        scene.render.fps, scene.render.fps_base = int(round(fps)), 1.0
    else:
        scene.render.fps, scene.render.fps_base = int(round(fps * 1000)), 1000.0
    result = bpy.ops.import_scene.gltf(filepath=asset, import_shading="FLAT")
    if result != {"FINISHED"}:
        raise SystemExit("blender_check: error: the import of %s returned %s" % (asset, result))

    problems = []
    obj, cam = bpy.data.objects.get("object"), bpy.data.objects.get("camera")
    if obj is None or obj.type != "MESH":
        raise SystemExit("blender_check: error: no mesh object named 'object' imported: %s" % [o.name for o in bpy.data.objects])
    if cam is None or cam.type != "CAMERA":
        raise SystemExit("blender_check: error: no camera object named 'camera' imported: %s" % [o.name for o in bpy.data.objects])
    if scene.camera is None:
        scene.camera = cam

    # The mesh's axes: in POV-Ray the glider's fin is up along +y and its green wing on
    # +z; in Blender's axes (x, z, y) they must be along +z and +y.
    mesh = obj.data
    def centre(material_name):
        index = mesh.materials.find(material_name)
        points = [mesh.vertices[v].co for p in mesh.polygons if p.material_index == index for v in p.vertices]
        if index < 0 or not points:
            return None
        return sum(points, Vector()) / len(points)
    fin, green, blue = centre("glider white"), centre("glider green"), centre("glider blue")
    if fin is not None and green is not None and blue is not None:
        if not (fin.z > abs(fin.y) and green.y > abs(green.z) and blue.y < -abs(blue.z)):
            problems.append("the mesh is not in Blender's axes (x, z, y) of POV-Ray's: fin centre %s, green wing %s, blue wing %s"
                            % (tuple(round(c, 3) for c in fin), tuple(round(c, 3) for c in green), tuple(round(c, 3) for c in blue)))
        # The glider's parts are closed: wound counter-clockwise seen from outside (as
        # glTF wants, and as Blender takes for the front), their signed volume is
        # positive; a mirror left without flipping the winding turns it negative.
        volume = 0.0
        for polygon in mesh.polygons:
            v = [mesh.vertices[k].co for k in polygon.vertices]
            volume += sum(v[0].dot(v[k].cross(v[k + 1])) for k in range(1, len(v) - 1)) / 6
        if volume <= 0:
            problems.append("the mesh's triangles wind inwards (signed volume %.4g)" % volume)
        mesh_axes = "fin +z, green wing +y, wound outwards (volume %.3g)" % volume
    else:
        mesh_axes = "not checked (not the default glider's materials)"

    # Where the importer put glTF time 0.
    first_keys = [fc.keyframe_points[0].co.x for o in (obj, cam) if o.animation_data and o.animation_data.action
                  for fc in o.animation_data.action.fcurves if len(fc.keyframe_points)]
    if not first_keys:
        raise SystemExit("blender_check: error: the import holds no animation of the object or the camera")
    offset = min(first_keys)
    if offset not in (0.0, 1.0):
        raise SystemExit("blender_check: error: the animation starts at Blender frame %g, neither 0 nor 1" % offset)

    extent = max([1.0] + [abs(c) for f in frames for c in f["KF_Transform"][9:12] + f["KF_Camera_Location"]])

    def difference(actual, expected):
        # The largest difference of the rotation parts and of the positions (over
        # `extent`), and the angle between the orientations: |A - E| (Frobenius) is
        # 2 sqrt(2) sin(angle / 2) for two rotations; None when A mirrors.
        rotation = max(abs(actual[r][c] - expected[r][c]) for r in range(3) for c in range(3))
        distance = max(abs(actual[r][3] - expected[r][3]) for r in range(3))
        frobenius = math.sqrt(sum((actual[r][c] - expected[r][c]) ** 2 for r in range(3) for c in range(3)))
        degrees = None if actual.to_3x3().determinant() < 0 else math.degrees(2 * math.asin(min(1.0, frobenius / (2 * math.sqrt(2)))))
        return rotation, distance, degrees

    def turn(degrees):
        return "a mirror" if degrees is None else "%.3g degrees" % degrees

    # Per node: the worst error (its frame), the worst turn in degrees and the worst
    # position error in units, and the frames beyond the tolerance.
    worst = {name: {"error": 0.0, "frame": 0, "degrees": 0.0, "distance": 0.0, "off": []} for name in ("object", "camera")}
    details = []
    depsgraph = bpy.context.evaluated_depsgraph_get()
    rate = scene.render.fps  # the importer's frames per glTF second
    if scene.render.fps_base != 1:
        print("blender_check: note: the importer ignores fps_base: at %g fps (%d/%g) it puts glTF time t on frame t * %d, "
              "so Blender plays the animation %g times too slowly; the frames are checked where the importer put them"
              % (fps, scene.render.fps, scene.render.fps_base, scene.render.fps, scene.render.fps_base))
    for i, frame in enumerate(frames):
        at = offset + (frame["KF_Time"] - t0) * rate
        whole = math.floor(at + 1e-9)
        scene.frame_set(whole, subframe=max(0.0, at - whole))
        for name, blender_object, expected in (("object", obj, expected_object(frame)), ("camera", cam, expected_camera(frame))):
            actual = blender_object.evaluated_get(depsgraph).matrix_world
            rotation, distance, degrees = difference(actual, expected)
            error = max(rotation, distance / extent)
            w = worst[name]
            if error > w["error"]:
                w["error"], w["frame"] = error, i
            if degrees is not None:
                w["degrees"] = max(w["degrees"], degrees)
            w["mirrored"] = w.get("mirrored", False) or degrees is None
            w["distance"] = max(w["distance"], distance)
            if error > tolerance:
                w["off"].append(i)
                if len(w["off"]) <= 3:
                    details.append("%s at frame %d (%s, Blender frame %g): rotation off by %.3g (%s), position by %.3g (of %g)\n"
                                   "  Blender  %s\n  expected %s"
                                   % (name, i, os.path.basename(frame["path"]), at, rotation, turn(degrees), distance, extent,
                                      [[round(actual[r][c], 6) for c in range(4)] for r in range(3)],
                                      [[round(expected[r][c], 6) for c in range(4)] for r in range(3)]))

    # The lens, at the first frame.
    camera = cam.data
    aspect = frames[0]["aspect"]
    perspective = gltf["cameras"][0]["perspective"]
    lens = blender_vertical_fov(camera, aspect)
    for what, value in (("the asset's yfov", perspective["yfov"]), ("frame 0's KF_Camera_Angle", vertical_fov(frames[0]))):
        if abs(lens - value) > tolerance * value:
            problems.append("the camera's vertical field of view is %.7g degrees (sensor fit %s), %s gives %.7g"
                            % (math.degrees(lens), camera.sensor_fit, what, math.degrees(value)))
    if "aspectRatio" in perspective and abs(perspective["aspectRatio"] - aspect) > 1e-6 * aspect:
        problems.append("the asset's aspectRatio is %.9g, the scenes' %.9g" % (perspective["aspectRatio"], aspect))
    pointers = [c for a in gltf.get("animations", []) for c in a["channels"] if c["target"].get("path") == "pointer"]
    zoom = max(abs(vertical_fov(f) - vertical_fov(frames[0])) for f in frames)
    if pointers:
        animated = camera.animation_data is not None and camera.animation_data.action is not None
        print("blender_check: note: %d KHR_animation_pointer channel(s) (%s) %s: the frames' vertical field of view "
              "moves up to %.4g degrees from the first frame's (Blender's lens, %.4g degrees)"
              % (len(pointers), ", ".join(c["target"].get("extensions", {}).get("KHR_animation_pointer", {}).get("pointer", "?") for c in pointers),
                 "imported" if animated else "not imported (Blender animates no lens)", math.degrees(zoom), math.degrees(lens)))
    elif zoom > tolerance * lens:
        problems.append("the asset has no yfov channel, but the frames' lens moves by up to %.4g degrees" % math.degrees(zoom))

    print("blender_check: %s imported by Blender %s: the animation from Blender frame %g at %g fps, mesh %s; "
          "lens %.6g degrees vertical (sensor fit %s, frame 0's %.6g)"
          % (os.path.basename(asset), bpy.app.version_string, offset, fps, mesh_axes,
             math.degrees(lens), camera.sensor_fit, math.degrees(vertical_fov(frames[0]))))
    for name in ("object", "camera"):
        w = worst[name]
        print("blender_check: %s: worst %.3g at frame %d; up to %s and %.3g units off; %d of %d frames beyond %g"
              % (name, w["error"], w["frame"], "a mirror" if w.get("mirrored") else "%.3g degrees" % w["degrees"],
                 w["distance"], len(w["off"]), len(frames), tolerance))
    if details or problems:
        for p in details + problems:
            print("blender_check: mismatch: " + p)
        print("blender_check: FAILED: %d frames: the object off at %d, the camera at %d%s"
              % (len(frames), len(worst["object"]["off"]), len(worst["camera"]["off"]),
                 "; " + "; ".join(problems) if problems else ""))
        sys.exit(1)
    print("blender_check: %d frames, object and camera within %.2g of the scenes"
          % (len(frames), max(worst["object"]["error"], worst["camera"]["error"])))
    sys.exit(0)


main()
