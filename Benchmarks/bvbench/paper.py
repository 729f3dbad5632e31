"""Chae and Shin's published numbers (../shared/docs/paper.md): ATI Radeon HD
5870, DirectX 11, 1024x1024 image, early ray termination in both methods."""

MACHINE = "ATI Radeon HD 5870 (1 GB), DirectX 11, 1024x1024 image"

# Table 1: data set -> (size, plain ray caster fps, {brick size: fps})
TABLE1 = {
    "Head": ("256^3", 96, {2: 27, 4: 119, 8: 204, 16: 209, 32: 168}),
    "Foot": ("512^3", 39, {2: 10, 4: 42, 8: 104, 16: 130, 32: 113}),
    "Engine (interior)": ("512^3", 32, {2: 84, 4: 279, 8: 422, 16: 402, 32: 302}),
    "Engine": ("512^3", 41, {2: 10, 4: 63, 8: 218, 16: 301, 32: 226}),
}
TABLE1_ORDER = ["Engine", "Engine (interior)", "Foot", "Head"]

# Table 2: re-cull time (ms) after an opacity change, 512^3 volume.
TABLE2 = {2: 25, 4: 0.377, 8: 0.32, 16: 0.315, 32: 0.309}


def ratio(name, size):
    _, base, fps = TABLE1[name]
    return fps[size] / float(base)
