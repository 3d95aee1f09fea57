format_version: 1
name: sim1
description: 'Sim1 after Table 5.8: 9 rooms, high-contrast dark wooden door frames on white walls, strong
  ceiling lamps and small windows; wide passageway without lintel between corridor and entrance hall (Section
  5.4.1, Figure 5.28).'
ceiling_height_m: 2.5
passage_contrast: high
lighting: interior
ceiling: {material: ordinary, appearance: ceiling, color: 0.9}
floor: {material: ordinary, appearance: parquet, color: 0.4}
home: {x: 12.6, y: 7.0, theta: 3.141593}
walls:
- start: [14.12, -0.24]
  end: [14.12, 9.44]
  thickness_m: 0.24
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [-0.24, -0.12]
  end: [14.24, -0.12]
  thickness_m: 0.24
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [14.24, 9.32]
  end: [-0.24, 9.32]
  thickness_m: 0.24
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [-0.12, 9.44]
  end: [-0.12, -0.24]
  thickness_m: 0.24
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [6.2, -0.05]
  end: [6.2, 4.85]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [9.6, -0.05]
  end: [9.6, 4.85]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [11.6, 4.75]
  end: [11.6, 6.25]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [2.65, 4.8]
  end: [-0.05, 4.8]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [6.25, 4.8]
  end: [2.55, 4.8]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [9.65, 4.8]
  end: [6.15, 4.8]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [11.65, 4.8]
  end: [9.55, 4.8]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [14.05, 4.8]
  end: [11.55, 4.8]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [2.6, 6.15]
  end: [2.6, 9.25]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [5.4, 6.15]
  end: [5.4, 9.25]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [6.8, 6.15]
  end: [6.8, 9.25]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [11.6, 6.15]
  end: [11.6, 9.25]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [5.45, 6.2]
  end: [2.55, 6.2]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [6.85, 6.2]
  end: [5.35, 6.2]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [11.65, 6.2]
  end: [6.75, 6.2]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
- start: [2.6, 6.25]
  end: [2.6, 4.75]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.85}
openings:
- start: [3.6, 4.8]
  end: [4.4, 4.8]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wood, color: 0.25}
- start: [6.2, 3.2]
  end: [6.2, 4.0]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wood, color: 0.25}
- start: [6.6, 4.8]
  end: [7.4, 4.8]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wood, color: 0.25}
- start: [12.2, 4.8]
  end: [13.0, 4.8]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wood, color: 0.25}
- start: [2.6, 5.1]
  end: [2.6, 5.9]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wood, color: 0.25}
- start: [4.2, 6.2]
  end: [5.0, 6.2]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wood, color: 0.25}
- start: [5.7, 6.2]
  end: [6.5, 6.2]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wood, color: 0.25}
- start: [7.6, 6.2]
  end: [8.4, 6.2]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wood, color: 0.25}
- start: [11.6, 6.6]
  end: [11.6, 7.4]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wood, color: 0.25}
- start: [11.6, 4.85]
  end: [11.6, 6.15]
  kind: passage
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.85}
windows:
- start: [1.0, -0.12]
  end: [2.0, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [4.0, -0.12]
  end: [5.0, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [-0.12, 1.9]
  end: [-0.12, 2.9]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [7.4, -0.12]
  end: [8.4, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [11.2, -0.12]
  end: [12.4, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [14.12, 3.4]
  end: [14.12, 4.4]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [-0.12, 6.5]
  end: [-0.12, 7.5]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [3.7, 9.32]
  end: [4.3, 9.32]
  sill_height_m: 1.4
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [7.5, 9.32]
  end: [8.5, 9.32]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [9.9, 9.32]
  end: [10.9, 9.32]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
furniture:
- kind: sofa
  label: sofa
  parts:
  - center: [2.575, 4.725]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.425, 4.725]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.425, 3.875]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [2.575, 3.875]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [1.5, 4.3]
    size: [2.2, 0.9]
    yaw_rad: 3.141593
    z: [0.06, 0.44]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [1.5, 4.65]
    size: [2.2, 0.2]
    yaw_rad: 3.141593
    z: [0.06, 0.85]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [2.5, 4.3]
    size: [0.2, 0.9]
    yaw_rad: 3.141593
    z: [0.06, 0.62]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.5, 4.3]
    size: [0.2, 0.9]
    yaw_rad: 3.141593
    z: [0.06, 0.62]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
- kind: table
  label: coffee table
  parts:
  - center: [1.025, 2.725]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [1.975, 2.725]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [1.975, 3.275]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [1.025, 3.275]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [1.5, 3.0]
    size: [1.0, 0.6]
    yaw_rad: 0.0
    z: [0.42, 0.45]
    surface: {material: glass, appearance: glass, color: 0.1}
- kind: cabinet
  label: tv cabinet
  parts:
  - center: [4.5, 0.28]
    size: [1.6, 0.45]
    yaw_rad: 0.0
    z: [0.0, 0.5]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [0.18, 1.39]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 0.51]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.01, 0.95]
    size: [0.9, 0.01]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 0.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 0.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 0.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 0.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 0.95]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: table
  label: dining table
  parts:
  - center: [4.125, 1.775]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [5.475, 1.775]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [5.475, 2.625]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [4.125, 2.625]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [4.8, 2.2]
    size: [1.4, 0.9]
    yaw_rad: 0.0
    z: [0.72, 0.75]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [4.6425, 1.3275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.6425, 1.7125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.2575, 1.7125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.2575, 1.3275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.45, 1.52]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.45, 1.33]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [4.2575, 3.0725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.2575, 2.6875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.6425, 2.6875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.6425, 3.0725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.45, 2.88]
    size: [0.42, 0.42]
    yaw_rad: -1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.45, 3.07]
    size: [0.04, 0.42]
    yaw_rad: -1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [5.3425, 1.3275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.3425, 1.7125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.9575, 1.7125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.9575, 1.3275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.15, 1.52]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.15, 1.33]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [4.9575, 3.0725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.9575, 2.6875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.3425, 2.6875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.3425, 3.0725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.15, 2.88]
    size: [0.42, 0.42]
    yaw_rad: -1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.15, 3.07]
    size: [0.04, 0.42]
    yaw_rad: -1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: box
  label: velvet curtain
  parts:
  - center: [0.9, 0.12]
    size: [0.2, 0.12]
    yaw_rad: 0.0
    z: [0.0, 2.3]
    surface: {material: velvet, appearance: velvet, color: 0.12}
- kind: box
  label: velvet curtain
  parts:
  - center: [2.1, 0.12]
    size: [0.2, 0.12]
    yaw_rad: 0.0
    z: [0.0, 2.3]
    surface: {material: velvet, appearance: velvet, color: 0.12}
- kind: counter
  label: counter
  parts:
  - center: [9.25, 1.55]
    size: [3.0, 0.6]
    yaw_rad: 1.570796
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: counter
  label: counter
  parts:
  - center: [7.6, 0.35]
    size: [2.6, 0.6]
    yaw_rad: 0.0
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: fridge
  parts:
  - center: [9.22, 4.3]
    size: [0.6, 0.65]
    yaw_rad: 1.570796
    z: [0.0, 1.8]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: table
  label: kitchen table
  parts:
  - center: [7.225, 2.125]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.975, 2.125]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.975, 2.675]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.225, 2.675]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.6, 2.4]
    size: [0.8, 0.6]
    yaw_rad: 0.0
    z: [0.72, 0.75]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [6.7575, 2.2075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.1425, 2.2075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.1425, 2.5925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [6.7575, 2.5925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [6.95, 2.4]
    size: [0.42, 0.42]
    yaw_rad: 0.0
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [6.76, 2.4]
    size: [0.04, 0.42]
    yaw_rad: 0.0
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [8.4425, 2.5925]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [8.0575, 2.5925]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [8.0575, 2.2075]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [8.4425, 2.2075]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [8.25, 2.4]
    size: [0.42, 0.42]
    yaw_rad: 3.141593
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [8.44, 2.4]
    size: [0.04, 0.42]
    yaw_rad: 3.141593
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: bed
  label: bed
  parts:
  - center: [13.92, 2.97]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.98, 2.97]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.98, 1.43]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [13.92, 1.43]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [12.95, 2.2]
    size: [2.0, 1.6]
    yaw_rad: 3.141593
    z: [0.12, 0.47]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [13.92, 2.2]
    size: [0.06, 1.6]
    yaw_rad: 3.141593
    z: [0.12, 0.95]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: nightstand
  parts:
  - center: [13.72, 1.1]
    size: [0.45, 0.4]
    yaw_rad: 0.0
    z: [0.0, 0.5]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: nightstand
  parts:
  - center: [13.72, 3.3]
    size: [0.45, 0.4]
    yaw_rad: 0.0
    z: [0.0, 0.5]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: closet
  label: wardrobe
  parts:
  - center: [9.95, 1.3]
    size: [2.0, 0.6]
    yaw_rad: 1.570796
    z: [0.0, 2.1]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: table
  label: small table
  parts:
  - center: [0.275, 8.475]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.67]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.925, 8.475]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.67]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.925, 8.925]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.67]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.275, 8.925]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.67]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.6, 8.7]
    size: [0.7, 0.5]
    yaw_rad: 0.0
    z: [0.67, 0.7]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [0.7925, 7.8575]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.7925, 8.2425]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.4075, 8.2425]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.4075, 7.8575]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.6, 8.05]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.6, 7.86]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: bed
  label: single bed
  parts:
  - center: [0.92, 5.33]
    size: [0.06, 0.06]
    yaw_rad: 1.570796
    z: [0.0, 0.05]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.92, 7.27]
    size: [0.06, 0.06]
    yaw_rad: 1.570796
    z: [0.0, 0.05]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.08, 7.27]
    size: [0.06, 0.06]
    yaw_rad: 1.570796
    z: [0.0, 0.05]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.08, 5.33]
    size: [0.06, 0.06]
    yaw_rad: 1.570796
    z: [0.0, 0.05]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.5, 6.3]
    size: [2.0, 0.9]
    yaw_rad: 1.570796
    z: [0.05, 0.4]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.5, 5.33]
    size: [0.06, 0.9]
    yaw_rad: 1.570796
    z: [0.05, 0.95]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [2.37, 7.36]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.37, 8.24]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.54, 7.8]
    size: [0.9, 0.01]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.37, 7.8]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.37, 7.8]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.37, 7.8]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.37, 7.8]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.37, 7.8]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: bathtub
  label: bathtub
  parts:
  - center: [3.5, 8.775]
    size: [1.7, 0.75]
    yaw_rad: 0.0
    z: [0.0, 0.55]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: box
  label: glass shower partition
  parts:
  - center: [4.45, 8.575]
    size: [1.15, 0.02]
    yaw_rad: 1.570796
    z: [0.0, 2.0]
    surface: {material: glass, appearance: glass, color: 0.1}
- kind: basin
  label: basin
  parts:
  - center: [2.85, 7.0]
    size: [0.6, 0.45]
    yaw_rad: 1.570796
    z: [0.0, 0.85]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: toilet
  label: toilet
  parts:
  - center: [6.1, 8.82]
    size: [0.4, 0.7]
    yaw_rad: 0.0
    z: [0.0, 0.4]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: basin
  label: basin
  parts:
  - center: [5.6, 7.6]
    size: [0.4, 0.3]
    yaw_rad: 1.570796
    z: [0.0, 0.85]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: desk
  label: desk
  parts:
  - center: [8.425, 8.475]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.975, 8.475]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.975, 9.125]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [8.425, 9.125]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.2, 8.8]
    size: [1.6, 0.7]
    yaw_rad: 0.0
    z: [0.71, 0.74]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.775, 8.8]
    size: [0.45, 0.63]
    yaw_rad: 0.0
    z: [0.0, 0.7]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [9.3925, 7.9075]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.3925, 8.2925]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.0075, 8.2925]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.0075, 7.9075]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.2, 8.1]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.2, 7.91]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [11.37, 6.56]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.37, 7.44]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.54, 7.0]
    size: [0.9, 0.01]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.37, 7.0]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.37, 7.0]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.37, 7.0]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.37, 7.0]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.37, 7.0]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [11.37, 7.51]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.37, 8.39]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.54, 7.95]
    size: [0.9, 0.01]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.37, 7.95]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.37, 7.95]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.37, 7.95]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.37, 7.95]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.37, 7.95]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: cabinet
  parts:
  - center: [7.3, 8.92]
    size: [0.8, 0.45]
    yaw_rad: 0.0
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: closet
  label: coat closet
  parts:
  - center: [13.65, 8.0]
    size: [1.6, 0.6]
    yaw_rad: 1.570796
    z: [0.0, 2.1]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: shoe cabinet
  parts:
  - center: [13.75, 6.0]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.0]
    surface: {material: ordinary, appearance: wood, color: 0.45}
floor_features:
- kind: threshold
  polygon:
  - [5.0, 6.14]
  - [5.0, 6.26]
  - [4.2, 6.26]
  - [4.2, 6.14]
  height_m: 0.0053
- kind: threshold
  polygon:
  - [6.5, 6.14]
  - [6.5, 6.26]
  - [5.7, 6.26]
  - [5.7, 6.14]
  height_m: 0.0053
- kind: carpet
  polygon:
  - [2.4, 2.2]
  - [2.4, 3.7]
  - [0.6, 3.7]
  - [0.6, 2.2]
  height_m: 0.006
- kind: carpet
  polygon:
  - [11.8, 1.2]
  - [11.8, 3.2]
  - [10.6, 3.2]
  - [10.6, 1.2]
  height_m: 0.0044
- kind: carpet
  polygon:
  - [10.0, 6.8]
  - [10.0, 7.6]
  - [8.4, 7.6]
  - [8.4, 6.8]
  height_m: 0.005
lights:
- kind: window
  position: [1.5, 0.4, 1.5]
  intensity: 0.6
  sets: [day]
- kind: window
  position: [4.5, 0.4, 1.5]
  intensity: 0.6
  sets: [day]
- kind: window
  position: [0.4, 2.4, 1.5]
  intensity: 0.6
  sets: [day]
- kind: window
  position: [7.9, 0.4, 1.5]
  intensity: 0.6
  sets: [day]
- kind: window
  position: [11.8, 0.4, 1.5]
  intensity: 0.72
  sets: [day]
- kind: window
  position: [13.6, 3.9, 1.5]
  intensity: 0.6
  sets: [day]
- kind: window
  position: [0.4, 7.0, 1.5]
  intensity: 0.6
  sets: [day]
- kind: window
  position: [4.0, 8.8, 1.75]
  intensity: 0.21
  sets: [day]
- kind: window
  position: [8.0, 8.8, 1.5]
  intensity: 0.6
  sets: [day]
- kind: window
  position: [10.4, 8.8, 1.5]
  intensity: 0.6
  sets: [day]
- kind: lamp
  position: [1.6, 2.4, 2.45]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [4.6, 2.4, 2.45]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [7.9, 2.4, 2.45]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [11.8, 2.4, 2.45]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [4.5, 5.5, 2.45]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [9.0, 5.5, 2.45]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [1.3, 7.0, 2.45]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [4.0, 7.7, 2.45]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [6.1, 7.7, 2.45]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [9.2, 7.7, 2.45]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [12.8, 7.0, 2.45]
  intensity: 3.0
  sets: [day, night]
rooms:
- name: living
  label: living room
  polygon:
  - [6.2, 0.0]
  - [6.2, 4.8]
  - [0.0, 4.8]
  - [0.0, 0.0]
- name: kitchen
  label: kitchen
  polygon:
  - [9.6, 0.0]
  - [9.6, 4.8]
  - [6.2, 4.8]
  - [6.2, 0.0]
- name: bedroom
  label: bedroom
  polygon:
  - [14.0, 0.0]
  - [14.0, 4.8]
  - [9.6, 4.8]
  - [9.6, 0.0]
- name: corridor
  label: corridor
  polygon:
  - [11.6, 4.8]
  - [11.6, 6.2]
  - [2.6, 6.2]
  - [2.6, 4.8]
- name: child
  label: bedroom
  polygon:
  - [2.6, 4.8]
  - [2.6, 9.2]
  - [0.0, 9.2]
  - [0.0, 4.8]
- name: bathroom
  label: bathroom
  polygon:
  - [5.4, 6.2]
  - [5.4, 9.2]
  - [2.6, 9.2]
  - [2.6, 6.2]
- name: wc
  label: wc
  polygon:
  - [6.8, 6.2]
  - [6.8, 9.2]
  - [5.4, 9.2]
  - [5.4, 6.2]
- name: study
  label: study
  polygon:
  - [11.6, 6.2]
  - [11.6, 9.2]
  - [6.8, 9.2]
  - [6.8, 6.2]
- name: hall
  label: hall
  polygon:
  - [14.0, 4.8]
  - [14.0, 9.2]
  - [11.6, 9.2]
  - [11.6, 4.8]
