#!/usr/bin/env python3
"""Writes tky-demo.wcell, the bundled demo cell (see doc/PROJECT_FORMAT.md, "The demo cell").

The layout is computed here so that every number in the cell has a reason:
  - the ABB IRB 2600-class arm stands on a 0.5 m pedestal at the world origin, facing +x
    (the pedestal lifts the shoulder so that the top of the joint is in the middle of the
    arm's 1.65 m reach; the 0.6 m x 0.6 m pedestal is drawn and is an obstacle for every link but the base);
  - a workbench 0.6 m wide, 1.3 m long and 0.7 m high, its long side along the chord, centred
    0.95 m in front of the robot (its near edge 0.65 m away, clear of the base and link 2);
  - a K joint of offshore proportions (chord 0.5 m x 20 mm x 1.6 m, brace stubs 0.273 m x
    12.7 mm x 0.65 m at 45 and 60 deg, 60 mm gap) on two V-block saddles on the bench, the chord
    turned 100 deg about the vertical and the joint rolled -30 deg about its chord (as a welder
    turns a joint on its V-blocks), so that the arm welds every one of the eight sections (four
    per brace) whole, within the joint limits and without touching the bench, the saddles or
    the joint (`weldcell-cli weld-path` shows each section's map): at -45 deg the saddles on the
    part's +y side were beyond the axis limits at every torch rotation, and 0.8 m braces put
    link 4 into the 60 deg brace at its heel; rolls of -25..-32 deg with braces of 0.5-0.65 m
    weld whole; of those, 0.65 m braces keep the registration sweep's cases found (shorter ones
    make the part too plain: at 0.6 m it was found 225 mm off 600 mm along y);
  - each V-block saddle is two steel plates tilted +-45 deg, their inner faces tangent to the
    chord: fixtures that exist in the real cell and not in the CAD model;
  - two Kinect v2-like sensors on tripods, 1.7 m high, their view directions perpendicular
    (one from the -y side, one from the +x side), both aimed at the joint;
  - goals: the approach pose of each weld section (geometry::makeWeldSections: 15 mm stand-off,
    torch axis on the bisector of the chord and brace normals), turned about the torch axis
    (free for a round nozzle) in 15 deg steps to the smallest turn the arm reaches collision-free
    (project::goalsFromSections with a collision check of the cell). This script writes the cell
    with empty goals; the goals are then added by
    `weldcell-cli goals tky-demo.wcell --from-sections --save tky-demo.wcell`.
Usage: make_tky_demo.py [--x X] [--roll DEG] [--yaw DEG] [--base-z Z] [--brace-length L] [--out FILE]
"""
import argparse
import json
import math

ap = argparse.ArgumentParser()
ap.add_argument("--x", type=float, default=0.95, help="chord axis distance from the robot base [m]")
ap.add_argument("--roll", type=float, default=-30.0, help="part roll about the chord axis [deg]")
ap.add_argument("--yaw", type=float, default=100.0, help="part yaw [deg] (90: chord along world y)")
ap.add_argument("--bench-height", type=float, default=0.70)
ap.add_argument("--bench-depth", type=float, default=0.6, help="bench size along world x [m]")
ap.add_argument("--base-z", type=float, default=0.5, help="robot base height (a pedestal) [m]")
ap.add_argument("--out", default="tky-demo.wcell")
ap.add_argument("--goals", default="", help="JSON file of goals (name, pose, source) to embed")
ap.add_argument("--brace-length", type=float, default=0.65, help="length of both braces from the chord axis [m]")
a = ap.parse_args()

R = 0.25                    # chord outer radius [m]
bench = {"size": [a.bench_depth, 1.3, a.bench_height]}
bench_x = a.x               # bench centred under the chord axis
bench_top = a.bench_height

# V-block: two plates tilted +-45 deg about the chord axis, inner faces tangent to the chord.
plate_t, plate_w, plate_len = 0.04, 0.22, 0.12   # thickness, width (in the V plane), length along the chord
s45 = math.sqrt(0.5)
# Contact points at +-45 deg from the bottom; plate centre = contact - inward normal * t/2,
# shifted down the face by (w/2 - 0.05) so 5 cm of plate rises above the contact point.
def plate_centre(side):
    # side = +1 (world +x side of the chord) or -1, in the vertical plane across the chord
    cy, cz = side * R * s45, -R * s45                 # contact point rel. chord axis (across, up)
    ny, nz = -side * s45, s45                         # unit normal towards the axis
    uy, uz = side * s45, s45                          # along the face, upwards-outwards
    down = plate_w / 2 - 0.05
    return (cy - ny * plate_t / 2 - uy * down, cz - nz * plate_t / 2 - uz * down)

# Lowest plate corner sits on the bench top: find the chord axis height.
def lowest(side):
    py, pz = plate_centre(side)
    corners = []
    for du in (-plate_w / 2, plate_w / 2):
        for dn in (-plate_t / 2, plate_t / 2):
            uz = s45
            nz = s45
            corners.append(pz + du * uz + dn * nz)
    return min(corners)
axis_z = bench_top - lowest(1)

yaw = math.radians(a.yaw)
cy_, sy_ = math.cos(yaw), math.sin(yaw)
def world_from_part(px, py, pz):
    """Part frame (chord along part x) to world, with the part's yaw; roll ignored for fixtures."""
    return [a.x + cy_ * px - sy_ * py, 0.0 + sy_ * px + cy_ * py, axis_z + pz]

fixtures = []
for name, px in (("saddle_left", -0.55), ("saddle_right", 0.55)):
    for side, tag in ((1, "a"), (-1, "b")):
        py, pz = plate_centre(side)
        xyz = world_from_part(px, py, pz)
        fixtures.append({"name": f"{name}_{tag}", "box": [plate_len, plate_w, plate_t],
                         "pose": {"xyz": [round(v, 6) for v in xyz],
                                  "rpy_deg": [side * 45.0, 0.0, a.yaw]}})

def look_at(eye, target):
    """rpy [deg] of an OpenCV camera frame (z forward, x right, y down) at eye looking at target."""
    z = [t - e for t, e in zip(target, eye)]
    n = math.sqrt(sum(c * c for c in z)); z = [c / n for c in z]
    up = [0, 0, 1]
    x = [z[1] * up[2] - z[2] * up[1], z[2] * up[0] - z[0] * up[2], z[0] * up[1] - z[1] * up[0]]
    n = math.sqrt(sum(c * c for c in x)); x = [c / n for c in x]
    y = [z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]]
    R_ = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]
    pitch = math.atan2(-R_[2][0], math.hypot(R_[0][0], R_[1][0]))
    roll = math.atan2(R_[2][1], R_[2][2])
    yaw_ = math.atan2(R_[1][0], R_[0][0])
    return [round(math.degrees(v), 6) for v in (roll, pitch, yaw_)]

target = [a.x, 0.0, axis_z + 0.25]
kinect = {"width": 512, "height": 424, "fx": 365.1, "fy": 365.1, "cx": 255.5, "cy": 211.5,
          "min_range": 0.5, "max_range": 4.5}
noise = {"type": "kinect", "sigma_a": 0.0012, "sigma_b": 0.0019, "sigma_z0": 0.4,
         "flying_pixel_probability": 0.5, "edge_jump": 0.05}
eyes = {"sensor_front": [a.x, -1.7, 1.7], "sensor_side": [a.x + 1.7, 0.0, 1.7]}
sensors = [{"name": n, "pose": {"xyz": e, "rpy_deg": look_at(e, target)}, "intrinsics": kinect, "noise": noise}
           for n, e in eyes.items()]

weld_procedure = {"travel_speed": 0.005, "standoff": 0.015, "work_angle_rule": "bisector",
                  "work_angle_offset_deg": 0.0, "travel_angle_deg": 10.0,
                  "weave": {"shape": "none", "width": 0.0, "frequency_hz": 0.0, "dwell_s": 0.0},
                  "approach_distance": 0.05, "retract_distance": 0.05, "approach_speed": 0.05,
                  "path_spacing": 0.002,
                  "passes": [{"lateral_offset": 0.0, "normal_offset": 0.0, "work_angle_offset_deg": 0.0}]}

cell = {
    "format": "weldcell-project",
    "version": 6,
    "name": "TKY demo",
    "description": "The paper's cell: an ABB IRB 2600-class arm with a swan-neck torch, a K joint of offshore "
                   "proportions on two V-block saddles on a workbench, two RGB-D sensors on tripods at right "
                   "angles. Generated by make_tky_demo.py.",
    "robot": {"urdf": "../../resources/robots/abb_irb2600/abb_irb2600.urdf",
              "package_paths": ["../../resources/robots"],
              "pose": {"xyz": [0.0, 0.0, a.base_z], "rpy_deg": [0.0, 0.0, 0.0]},
              "pedestal": [0.6, 0.6, a.base_z]},
    "tool": {"name": "swan_neck_torch", "file": "../../resources/tools/swan_neck_torch/swan_neck_torch.tool.json"},
    "workbench": {"size": bench["size"], "pose": {"xyz": [bench_x, 0.0, bench_top / 2], "rpy_deg": [0.0, 0.0, a.yaw - 90.0]}},
    "work_frame": {"xyz": [bench_x, 0.0, bench_top], "rpy_deg": [0.0, 0.0, a.yaw - 90.0]},
    "workpiece": {
        "name": "K joint",
        "tubular_joint": {"type": "K", "chord_outer_diameter": 0.5, "chord_wall_thickness": 0.02,
                          "chord_length": 1.6, "gap": 0.06,
                          "braces": [{"outer_diameter": 0.273, "wall_thickness": 0.0127, "length": a.brace_length, "angle_deg": 45.0},
                                     {"outer_diameter": 0.273, "wall_thickness": 0.0127, "length": a.brace_length, "angle_deg": 60.0}]},
        "weld_sections": {"per_brace": 4, "standoff": 0.015, "work_angle_deg": 0.0, "travel_angle_deg": 0.0},
        # The weld procedure's defaults (weld/WeldProcedure.hpp): GMAW at 5 mm/s, 15 mm contact tip to
        # work, the torch on the bisector of the dihedral angle pushing 10 deg, no weave, one pass.
        "weld_procedure": weld_procedure,
        "pose": {"xyz": [a.x, 0.0, round(axis_z, 6)], "rpy_deg": [a.roll, 0.0, a.yaw]},
    },
    "fixtures": fixtures,
    "sensors": sensors,
    "home_deg": [0.0, 0.0, 0.0, 0.0, 30.0, 0.0],
    "goals": json.load(open(a.goals)) if a.goals else [],
    "planner": {"planner": "BiTRRT", "objective": "integral_cost", "time_limit_s": 5.0, "seed": 1,
                "weight_position": 1.0, "weight_orientation": 1.0, "range_rad": 0.0,
                "collision_resolution_rad": 0.0175, "simplify": True, "velocity_scale": 0.5,
                "acceleration_scale": 0.5},
}
with open(a.out, "w") as f:
    json.dump(cell, f, indent=2)
    f.write("\n")
print(f"wrote {a.out}: chord axis at z = {axis_z:.4f} m, bench top {bench_top} m")
