// A valid scene that sets every key to a value different from its default: the parser test reads
// every key back from it (scene_parser_test.cpp), the mutation test mutates it
// (scene_parser_fuzz_test.cpp).
#pragma once

#include <string>

namespace fixdec::test {

inline const std::string kFullScene = R"(# every key, none at its default
name = "full-scene"
description = "every key"
seed = 42
oracles = ["proximity", "fcl", "libccd"]
export_meshes = true

[cloth]
nx = 12
ny = 9
width = 2.5
height = 1.5
mass = 0.75
origin = [1, 2.5, -3]
axis_u = [3, 4, 0]
axis_v = [0, 0, -2]
k_structural = 1234.5
k_shear = 678
k_bend = 9.5
thickness = 0.02
strain_limit = 0.25
neighbour_rings = 3
jitter = 0.001
shape = "accordion"
fold_layers = 3
fold_gap = 0.005

[time]
dt = 0.01
substeps = 7
frames = 250

[limits]
max_particles = 5000
max_frames = 1000
max_substeps = 20

[gate]
enabled = false
max_penetrations = 3
max_missed_contacts = 7

[[pins]]
node = [3, 4]
path = [ {t = 0.5, offset = [0, 0, 0]}, {t = 2, offset = [0.1, -0.2, 0.3]} ]

[[pins]]
corner = "bottom-right"

[[effects]]
type = "gravity"
g = [0, 0, -1.62]

[[effects]]
type = "damping"
coefficient = 0.3

[[effects]]
type = "springs"
iterations = 12

[[effects]]
type = "bending"
iterations = 3

[[effects]]
type = "wind"
direction = [0, 2, 0]
strength = 1.5
turbulence = 0.2
frequency = 2.5

[[effects]]
type = "strain_limit"
iterations = 77
method = "pbd"

[[effects]]
type = "sphere"
center = [0.5, -0.5, 0.25]
radius = 0.3
friction = 0.4

[[effects]]
type = "plane"
point = [0, -2, 0]
normal = [0, 0, 5]
friction = 0.6

[[effects]]
type = "push"
center = [0.2, 0.1, 1]
radius = 0.15
velocity = [0, 0, -0.5]
start = 0.25
stop = 1.75
friction = 0.05

[[effects]]
type = "twist"
edge = "left"
rate = -1.25
start = 0.5
stop = 3

[[effects]]
type = "squeeze"
edges = ["right", "left"]
speed = 0.2
min_gap = 0.1
start = 1
stop = 4

[[effects]]
type = "self_collision"
broadphase = "dbscan"
response = "pcm"
iterations = 9
k = 3
dense_k = 0
centroid_stride = 5
radius_mode = "fixed"
threads = 2
skin = 0.5
dbscan_eps = 0.03
dbscan_min_points = 6
restitution = 0.35
friction = 0.45
)";

}  // namespace fixdec::test
