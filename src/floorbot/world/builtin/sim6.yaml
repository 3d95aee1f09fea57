format_version: 1
name: sim6
description: 'Additional test apartment after Section 5.3.4 and Figure 5.26 (not in Table 5.8): wide passageway
  to the top-left library, small tightly connected rooms top right, furniture subdividing the living room.'
ceiling_height_m: 2.5
passage_contrast: medium
lighting: mixed
ceiling: {material: ordinary, appearance: ceiling, color: 0.9}
floor: {material: ordinary, appearance: parquet, color: 0.42}
home: {x: 5.0, y: 4.8, theta: 0.0}
walls:
- start: [11.12, -0.24]
  end: [11.12, 7.84]
  thickness_m: 0.24
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [-0.24, -0.12]
  end: [11.24, -0.12]
  thickness_m: 0.24
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [11.24, 7.72]
  end: [-0.24, 7.72]
  thickness_m: 0.24
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [-0.12, 7.84]
  end: [-0.12, -0.24]
  thickness_m: 0.24
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [5.6, -0.05]
  end: [5.6, 4.25]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [7.6, -0.05]
  end: [7.6, 4.25]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [4.0, 4.15]
  end: [4.0, 7.65]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [8.6, 4.15]
  end: [8.6, 5.45]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [4.05, 4.2]
  end: [-0.05, 4.2]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [5.55, 4.2]
  end: [7.65, 4.2]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [5.65, 4.2]
  end: [3.95, 4.2]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [7.55, 4.2]
  end: [8.65, 4.2]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [11.05, 4.2]
  end: [8.55, 4.2]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [6.6, 5.35]
  end: [6.6, 7.65]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [8.6, 5.35]
  end: [8.6, 5.85]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [8.65, 5.4]
  end: [6.55, 5.4]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [8.6, 5.75]
  end: [8.6, 7.65]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [9.8, 5.75]
  end: [9.8, 7.65]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [9.85, 5.8]
  end: [8.55, 5.8]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
- start: [11.05, 5.8]
  end: [9.75, 5.8]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.75}
openings:
- start: [0.8, 4.2]
  end: [2.8, 4.2]
  kind: passage
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.75}
- start: [4.4, 4.2]
  end: [5.2, 4.2]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.5}
- start: [5.6, 2.6]
  end: [5.6, 3.4]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.5}
- start: [6.2, 4.2]
  end: [7.0, 4.2]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.5}
- start: [7.7, 4.2]
  end: [8.5, 4.2]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.5}
- start: [7.2, 5.4]
  end: [8.0, 5.4]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.5}
- start: [8.6, 4.4]
  end: [8.6, 5.2]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.5}
- start: [8.6, 6.3]
  end: [8.6, 7.1]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.5}
- start: [10.0, 5.8]
  end: [10.8, 5.8]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.5}
windows:
- start: [0.5, -0.12]
  end: [2.1, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [3.4, -0.12]
  end: [5.0, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [-0.12, 1.8]
  end: [-0.12, 3.0]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [0.6, 7.72]
  end: [1.8, 7.72]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [2.5, 7.72]
  end: [3.5, 7.72]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [6.1, -0.12]
  end: [7.1, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [8.5, -0.12]
  end: [10.1, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [11.12, 3.0]
  end: [11.12, 4.0]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [11.12, 4.7]
  end: [11.12, 5.3]
  sill_height_m: 1.4
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [8.95, 7.72]
  end: [9.45, 7.72]
  sill_height_m: 1.5
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
furniture:
- kind: shelf
  label: room divider shelf
  parts:
  - center: [2.8, 0.11]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.8, 1.89]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.97, 1.0]
    size: [1.8, 0.01]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.8, 1.0]
    size: [1.8, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.8, 1.0]
    size: [1.8, 0.35]
    yaw_rad: 1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.8, 1.0]
    size: [1.8, 0.35]
    yaw_rad: 1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.8, 1.0]
    size: [1.8, 0.35]
    yaw_rad: 1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.8, 1.0]
    size: [1.8, 0.35]
    yaw_rad: 1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: sideboard
  parts:
  - center: [2.8, 3.0]
    size: [1.0, 0.45]
    yaw_rad: 1.570796
    z: [0.0, 0.8]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: sofa
  label: sofa
  parts:
  - center: [0.325, 0.075]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [2.275, 0.075]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [2.275, 0.925]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.325, 0.925]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [1.3, 0.5]
    size: [2.0, 0.9]
    yaw_rad: 0.0
    z: [0.06, 0.44]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [1.3, 0.15]
    size: [2.0, 0.2]
    yaw_rad: 0.0
    z: [0.06, 0.85]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.4, 0.5]
    size: [0.2, 0.9]
    yaw_rad: 0.0
    z: [0.06, 0.62]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [2.2, 0.5]
    size: [0.2, 0.9]
    yaw_rad: 0.0
    z: [0.06, 0.62]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
- kind: table
  label: coffee table
  parts:
  - center: [0.825, 1.375]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.775, 1.375]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.775, 1.925]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.825, 1.925]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.3, 1.65]
    size: [1.0, 0.6]
    yaw_rad: 0.0
    z: [0.42, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: tv cabinet
  parts:
  - center: [0.28, 3.3]
    size: [1.2, 0.45]
    yaw_rad: -1.570796
    z: [0.0, 0.5]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: table
  label: dining table
  parts:
  - center: [3.525, 1.575]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [4.875, 1.575]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [4.875, 2.425]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [3.525, 2.425]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [4.2, 2.0]
    size: [1.4, 0.9]
    yaw_rad: 0.0
    z: [0.72, 0.75]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [4.0425, 1.1275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.0425, 1.5125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.6575, 1.5125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.6575, 1.1275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.85, 1.32]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.85, 1.13]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [3.6575, 2.8725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.6575, 2.4875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.0425, 2.4875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.0425, 2.8725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.85, 2.68]
    size: [0.42, 0.42]
    yaw_rad: -1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.85, 2.87]
    size: [0.04, 0.42]
    yaw_rad: -1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [4.7425, 1.1275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.7425, 1.5125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.3575, 1.5125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.3575, 1.1275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.55, 1.32]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.55, 1.13]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [4.3575, 2.8725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.3575, 2.4875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.7425, 2.4875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.7425, 2.8725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.55, 2.68]
    size: [0.42, 0.42]
    yaw_rad: -1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.55, 2.87]
    size: [0.04, 0.42]
    yaw_rad: -1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: box
  label: velvet curtain
  parts:
  - center: [0.12, 1.7]
    size: [0.12, 0.2]
    yaw_rad: 0.0
    z: [0.0, 2.3]
    surface: {material: velvet, appearance: velvet, color: 0.12}
- kind: box
  label: velvet curtain
  parts:
  - center: [0.12, 3.1]
    size: [0.12, 0.2]
    yaw_rad: 0.0
    z: [0.0, 2.3]
    surface: {material: velvet, appearance: velvet, color: 0.12}
- kind: shelf
  label: shelf
  parts:
  - center: [0.18, 5.44]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 4.56]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.01, 5.0]
    size: [0.9, 0.01]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 5.0]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 5.0]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 5.0]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 5.0]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 5.0]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [0.18, 6.39]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 5.51]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.01, 5.95]
    size: [0.9, 0.01]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 5.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 5.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 5.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 5.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 5.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [0.18, 7.34]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 6.46]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.01, 6.9]
    size: [0.9, 0.01]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 6.9]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 6.9]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 6.9]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 6.9]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 6.9]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: desk
  label: desk
  parts:
  - center: [3.275, 6.675]
    size: [0.05, 0.05]
    yaw_rad: -1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.275, 5.325]
    size: [0.05, 0.05]
    yaw_rad: -1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.925, 5.325]
    size: [0.05, 0.05]
    yaw_rad: -1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.925, 6.675]
    size: [0.05, 0.05]
    yaw_rad: -1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.6, 6.0]
    size: [1.4, 0.7]
    yaw_rad: -1.570796
    z: [0.71, 0.74]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.6, 5.525]
    size: [0.45, 0.63]
    yaw_rad: -1.570796
    z: [0.0, 0.7]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [2.7075, 5.8075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.0925, 5.8075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.0925, 6.1925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.7075, 6.1925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.9, 6.0]
    size: [0.42, 0.42]
    yaw_rad: 0.0
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.71, 6.0]
    size: [0.04, 0.42]
    yaw_rad: 0.0
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: counter
  label: counter
  parts:
  - center: [7.25, 1.9]
    size: [3.4, 0.6]
    yaw_rad: 1.570796
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: fridge
  parts:
  - center: [5.95, 0.38]
    size: [0.6, 0.65]
    yaw_rad: 0.0
    z: [0.0, 1.8]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: bed
  label: bed
  parts:
  - center: [10.92, 2.77]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [8.98, 2.77]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [8.98, 1.23]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.92, 1.23]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.95, 2.0]
    size: [2.0, 1.6]
    yaw_rad: 3.141593
    z: [0.12, 0.47]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [10.92, 2.0]
    size: [0.06, 1.6]
    yaw_rad: 3.141593
    z: [0.12, 0.95]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: closet
  label: wardrobe
  parts:
  - center: [7.95, 1.4]
    size: [2.0, 0.6]
    yaw_rad: 1.570796
    z: [0.0, 2.1]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: nightstand
  parts:
  - center: [10.72, 3.1]
    size: [0.45, 0.4]
    yaw_rad: 0.0
    z: [0.0, 0.5]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: closet
  label: coat closet
  parts:
  - center: [6.3, 7.0]
    size: [0.9, 0.5]
    yaw_rad: 1.570796
    z: [0.0, 2.0]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: cabinet
  parts:
  - center: [7.6, 7.35]
    size: [0.8, 0.4]
    yaw_rad: 0.0
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: bathtub
  label: bathtub
  parts:
  - center: [10.1, 4.625]
    size: [1.7, 0.75]
    yaw_rad: 0.0
    z: [0.0, 0.55]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: basin
  label: basin
  parts:
  - center: [10.8, 5.5]
    size: [0.4, 0.3]
    yaw_rad: 1.570796
    z: [0.0, 0.85]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: toilet
  label: toilet
  parts:
  - center: [9.2, 7.25]
    size: [0.4, 0.65]
    yaw_rad: 0.0
    z: [0.0, 0.4]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: storage shelf
  parts:
  - center: [10.8, 6.31]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.8, 7.49]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.97, 6.9]
    size: [1.2, 0.01]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.8, 6.9]
    size: [1.2, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.8, 6.9]
    size: [1.2, 0.35]
    yaw_rad: 1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.8, 6.9]
    size: [1.2, 0.35]
    yaw_rad: 1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.8, 6.9]
    size: [1.2, 0.35]
    yaw_rad: 1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.8, 6.9]
    size: [1.2, 0.35]
    yaw_rad: 1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
floor_features:
- kind: threshold
  polygon:
  - [8.66, 4.4]
  - [8.66, 5.2]
  - [8.54, 5.2]
  - [8.54, 4.4]
  height_m: 0.0053
- kind: threshold
  polygon:
  - [8.66, 6.3]
  - [8.66, 7.1]
  - [8.54, 7.1]
  - [8.54, 6.3]
  height_m: 0.0053
- kind: carpet
  polygon:
  - [2.2, 1.1]
  - [2.2, 2.4]
  - [0.5, 2.4]
  - [0.5, 1.1]
  height_m: 0.0052
- kind: carpet
  polygon:
  - [2.4, 5.0]
  - [2.4, 6.8]
  - [1.0, 6.8]
  - [1.0, 5.0]
  height_m: 0.0058
lights:
- kind: window
  position: [1.3, 0.4, 1.5]
  intensity: 1.344
  sets: [day]
- kind: window
  position: [4.2, 0.4, 1.5]
  intensity: 1.344
  sets: [day]
- kind: window
  position: [0.4, 2.4, 1.5]
  intensity: 1.008
  sets: [day]
- kind: window
  position: [1.2, 7.2, 1.5]
  intensity: 1.008
  sets: [day]
- kind: window
  position: [3.0, 7.2, 1.5]
  intensity: 0.84
  sets: [day]
- kind: window
  position: [6.6, 0.4, 1.5]
  intensity: 0.84
  sets: [day]
- kind: window
  position: [9.3, 0.4, 1.5]
  intensity: 1.344
  sets: [day]
- kind: window
  position: [10.6, 3.5, 1.5]
  intensity: 0.84
  sets: [day]
- kind: window
  position: [10.6, 5.0, 1.75]
  intensity: 0.294
  sets: [day]
- kind: window
  position: [9.2, 7.2, 1.8]
  intensity: 0.21
  sets: [day]
- kind: lamp
  position: [1.4, 2.2, 2.45]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [4.2, 2.2, 2.45]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [2.0, 5.9, 2.45]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [6.6, 2.1, 2.45]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [9.3, 2.1, 2.45]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [9.8, 5.0, 2.45]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [9.2, 6.7, 2.45]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [5.3, 4.8, 2.45]
  intensity: 1.5
  sets: [day, night]
- kind: lamp
  position: [5.3, 6.5, 2.45]
  intensity: 1.5
  sets: [day, night]
- kind: lamp
  position: [7.6, 6.5, 2.45]
  intensity: 1.5
  sets: [day, night]
- kind: lamp
  position: [10.4, 6.7, 2.45]
  intensity: 1.5
  sets: [day, night]
rooms:
- name: living
  label: living room
  polygon:
  - [5.6, 0.0]
  - [5.6, 4.2]
  - [0.0, 4.2]
  - [0.0, 0.0]
- name: library
  label: study
  polygon:
  - [4.0, 4.2]
  - [4.0, 7.6]
  - [0.0, 7.6]
  - [0.0, 4.2]
- name: hall
  label: hall
  polygon:
  - [8.6, 5.4]
  - [6.6, 5.4]
  - [6.6, 7.6]
  - [4.0, 7.6]
  - [4.0, 4.2]
  - [8.6, 4.2]
- name: kitchen
  label: kitchen
  polygon:
  - [7.6, 0.0]
  - [7.6, 4.2]
  - [5.6, 4.2]
  - [5.6, 0.0]
- name: bedroom
  label: bedroom
  polygon:
  - [11.0, 0.0]
  - [11.0, 4.2]
  - [7.6, 4.2]
  - [7.6, 0.0]
- name: vestibule
  label: hall
  polygon:
  - [8.6, 5.4]
  - [8.6, 7.6]
  - [6.6, 7.6]
  - [6.6, 5.4]
- name: bathroom
  label: bathroom
  polygon:
  - [11.0, 4.2]
  - [11.0, 5.8]
  - [8.6, 5.8]
  - [8.6, 4.2]
- name: wc
  label: wc
  polygon:
  - [9.8, 5.8]
  - [9.8, 7.6]
  - [8.6, 7.6]
  - [8.6, 5.8]
- name: storage
  label: storage
  polygon:
  - [11.0, 5.8]
  - [11.0, 7.6]
  - [9.8, 7.6]
  - [9.8, 5.8]
