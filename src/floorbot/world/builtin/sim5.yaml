format_version: 1
name: sim5
description: 'Sim5 after Table 5.8: 7 rooms, high-contrast dark lacquered frames on plaster walls, strong
  lamps and small windows; wide doorway between hall and living room; glass partition and sideboard
  subdivide the living room.'
ceiling_height_m: 2.45
passage_contrast: high
lighting: interior
ceiling: {material: ordinary, appearance: plaster, color: 0.85}
floor: {material: ordinary, appearance: tiles, color: 0.6}
home: {x: 9.4, y: 5.0, theta: 3.141593}
walls:
- start: [10.52, -0.24]
  end: [10.52, 8.04]
  thickness_m: 0.24
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [-0.24, -0.12]
  end: [10.64, -0.12]
  thickness_m: 0.24
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [10.64, 7.92]
  end: [-0.24, 7.92]
  thickness_m: 0.24
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [-0.12, 8.04]
  end: [-0.12, -0.24]
  thickness_m: 0.24
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [5.0, -0.05]
  end: [5.0, 4.45]
  thickness_m: 0.1
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [7.4, -0.05]
  end: [7.4, 4.45]
  thickness_m: 0.1
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [2.8, 4.35]
  end: [2.8, 5.85]
  thickness_m: 0.1
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [5.05, 4.4]
  end: [2.75, 4.4]
  thickness_m: 0.1
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [7.45, 4.4]
  end: [4.95, 4.4]
  thickness_m: 0.1
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [10.45, 4.4]
  end: [7.35, 4.4]
  thickness_m: 0.1
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [2.8, 5.75]
  end: [2.8, 7.85]
  thickness_m: 0.1
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [5.6, 5.75]
  end: [5.6, 7.85]
  thickness_m: 0.1
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [6.8, 5.75]
  end: [6.8, 7.85]
  thickness_m: 0.1
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [5.65, 5.8]
  end: [2.75, 5.8]
  thickness_m: 0.1
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [6.85, 5.8]
  end: [5.55, 5.8]
  thickness_m: 0.1
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
- start: [10.45, 5.8]
  end: [6.75, 5.8]
  thickness_m: 0.1
  height_m: 2.45
  surface: {material: ordinary, appearance: plaster, color: 0.8}
openings:
- start: [2.8, 4.5]
  end: [2.8, 5.7]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: lacquer, color: 0.2}
- start: [5.0, 1.0]
  end: [5.0, 1.8]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: lacquer, color: 0.2}
- start: [5.6, 4.4]
  end: [6.4, 4.4]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: lacquer, color: 0.2}
- start: [8.4, 4.4]
  end: [9.2, 4.4]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: lacquer, color: 0.2}
- start: [3.4, 5.8]
  end: [4.2, 5.8]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: lacquer, color: 0.2}
- start: [5.8, 5.8]
  end: [6.6, 5.8]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: lacquer, color: 0.2}
- start: [7.4, 5.8]
  end: [8.2, 5.8]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: lacquer, color: 0.2}
windows:
- start: [0.7, -0.12]
  end: [1.7, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [3.1, -0.12]
  end: [4.1, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [-0.12, 5.6]
  end: [-0.12, 6.6]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [0.95, 7.92]
  end: [1.85, 7.92]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [5.75, -0.12]
  end: [6.65, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [8.4, -0.12]
  end: [9.4, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [10.52, 1.7]
  end: [10.52, 2.7]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [8.1, 7.92]
  end: [9.1, 7.92]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [10.52, 6.4]
  end: [10.52, 7.2]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
furniture:
- kind: sofa
  label: sofa
  parts:
  - center: [1.325, 0.075]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [3.475, 0.075]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [3.475, 0.925]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [1.325, 0.925]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [2.4, 0.5]
    size: [2.2, 0.9]
    yaw_rad: 0.0
    z: [0.06, 0.44]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [2.4, 0.15]
    size: [2.2, 0.2]
    yaw_rad: 0.0
    z: [0.06, 0.85]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [1.4, 0.5]
    size: [0.2, 0.9]
    yaw_rad: 0.0
    z: [0.06, 0.62]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [3.4, 0.5]
    size: [0.2, 0.9]
    yaw_rad: 0.0
    z: [0.06, 0.62]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
- kind: table
  label: coffee table
  parts:
  - center: [1.925, 1.425]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.875, 1.425]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.875, 1.975]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.925, 1.975]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.4, 1.7]
    size: [1.0, 0.6]
    yaw_rad: 0.0
    z: [0.42, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: sideboard
  parts:
  - center: [2.4, 3.5]
    size: [1.6, 0.45]
    yaw_rad: 3.141593
    z: [0.0, 0.8]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [0.18, 2.64]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 1.76]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.01, 2.2]
    size: [0.9, 0.01]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 2.2]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 2.2]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 2.2]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 2.2]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.18, 2.2]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: box
  label: glass partition
  parts:
  - center: [0.825, 4.6]
    size: [1.55, 0.02]
    yaw_rad: 0.0
    z: [0.0, 2.0]
    surface: {material: glass, appearance: glass, color: 0.1}
- kind: table
  label: dining table
  parts:
  - center: [1.775, 5.725]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [1.775, 6.875]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [1.025, 6.875]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [1.025, 5.725]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [1.4, 6.3]
    size: [1.2, 0.8]
    yaw_rad: 1.570796
    z: [0.72, 0.75]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [0.3875, 5.8075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.7725, 5.8075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.7725, 6.1925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.3875, 6.1925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.58, 6.0]
    size: [0.42, 0.42]
    yaw_rad: 0.0
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.39, 6.0]
    size: [0.04, 0.42]
    yaw_rad: 0.0
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [2.4125, 6.1925]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.0275, 6.1925]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.0275, 5.8075]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.4125, 5.8075]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.22, 6.0]
    size: [0.42, 0.42]
    yaw_rad: 3.141593
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.41, 6.0]
    size: [0.04, 0.42]
    yaw_rad: 3.141593
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [0.3875, 6.4075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.7725, 6.4075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.7725, 6.7925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.3875, 6.7925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.58, 6.6]
    size: [0.42, 0.42]
    yaw_rad: 0.0
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.39, 6.6]
    size: [0.04, 0.42]
    yaw_rad: 0.0
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [2.4125, 6.7925]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.0275, 6.7925]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.0275, 6.4075]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.4125, 6.4075]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.22, 6.6]
    size: [0.42, 0.42]
    yaw_rad: 3.141593
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.41, 6.6]
    size: [0.04, 0.42]
    yaw_rad: 3.141593
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: box
  label: velvet curtain
  parts:
  - center: [0.12, 5.5]
    size: [0.12, 0.2]
    yaw_rad: 0.0
    z: [0.0, 2.3]
    surface: {material: velvet, appearance: velvet, color: 0.12}
- kind: box
  label: velvet curtain
  parts:
  - center: [0.12, 6.7]
    size: [0.12, 0.2]
    yaw_rad: 0.0
    z: [0.0, 2.3]
    surface: {material: velvet, appearance: velvet, color: 0.12}
- kind: counter
  label: counter
  parts:
  - center: [7.05, 2.0]
    size: [3.6, 0.6]
    yaw_rad: 1.570796
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: counter
  label: counter
  parts:
  - center: [5.95, 0.35]
    size: [1.7, 0.6]
    yaw_rad: 0.0
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: fridge
  parts:
  - center: [5.35, 3.8]
    size: [0.6, 0.65]
    yaw_rad: 0.0
    z: [0.0, 1.8]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: bed
  label: bed
  parts:
  - center: [7.48, 1.23]
    size: [0.06, 0.06]
    yaw_rad: 0.0
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.42, 1.23]
    size: [0.06, 0.06]
    yaw_rad: 0.0
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.42, 2.77]
    size: [0.06, 0.06]
    yaw_rad: 0.0
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.48, 2.77]
    size: [0.06, 0.06]
    yaw_rad: 0.0
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [8.45, 2.0]
    size: [2.0, 1.6]
    yaw_rad: 0.0
    z: [0.12, 0.47]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [7.48, 2.0]
    size: [0.06, 1.6]
    yaw_rad: 0.0
    z: [0.12, 0.95]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: closet
  label: wardrobe
  parts:
  - center: [9.8, 4.05]
    size: [1.1, 0.6]
    yaw_rad: 0.0
    z: [0.0, 2.1]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: nightstand
  parts:
  - center: [7.65, 0.95]
    size: [0.4, 0.4]
    yaw_rad: 0.0
    z: [0.0, 0.5]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: nightstand
  parts:
  - center: [7.65, 3.05]
    size: [0.4, 0.4]
    yaw_rad: 0.0
    z: [0.0, 0.5]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: shoe cabinet
  parts:
  - center: [9.9, 5.6]
    size: [0.8, 0.3]
    yaw_rad: 0.0
    z: [0.0, 1.0]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: bathtub
  label: bathtub
  parts:
  - center: [4.2, 7.375]
    size: [1.7, 0.75]
    yaw_rad: 0.0
    z: [0.0, 0.55]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: basin
  label: basin
  parts:
  - center: [3.08, 6.4]
    size: [0.6, 0.45]
    yaw_rad: 1.570796
    z: [0.0, 0.85]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: washing machine
  parts:
  - center: [5.25, 6.2]
    size: [0.6, 0.6]
    yaw_rad: 0.0
    z: [0.0, 0.85]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: toilet
  label: toilet
  parts:
  - center: [6.2, 7.425]
    size: [0.4, 0.65]
    yaw_rad: 0.0
    z: [0.0, 0.4]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: basin
  label: basin
  parts:
  - center: [5.8, 6.9]
    size: [0.4, 0.3]
    yaw_rad: 1.570796
    z: [0.0, 0.85]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: desk
  label: desk
  parts:
  - center: [8.525, 7.125]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.075, 7.125]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.075, 7.775]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [8.525, 7.775]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.3, 7.45]
    size: [1.6, 0.7]
    yaw_rad: 0.0
    z: [0.71, 0.74]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.875, 7.45]
    size: [0.45, 0.63]
    yaw_rad: 0.0
    z: [0.0, 0.7]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [9.4925, 6.6075]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.4925, 6.9925]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.1075, 6.9925]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.1075, 6.6075]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.3, 6.8]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.3, 6.61]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [7.025, 7.34]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.025, 6.46]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [6.855, 6.9]
    size: [0.9, 0.01]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.025, 6.9]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.025, 6.9]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.025, 6.9]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.025, 6.9]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.025, 6.9]
    size: [0.9, 0.35]
    yaw_rad: -1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
floor_features:
- kind: threshold
  polygon:
  - [4.2, 5.74]
  - [4.2, 5.86]
  - [3.4, 5.86]
  - [3.4, 5.74]
  height_m: 0.0053
- kind: threshold
  polygon:
  - [6.6, 5.74]
  - [6.6, 5.86]
  - [5.8, 5.86]
  - [5.8, 5.74]
  height_m: 0.0053
- kind: carpet
  polygon:
  - [3.5, 1.1]
  - [3.5, 2.4]
  - [1.3, 2.4]
  - [1.3, 1.1]
  height_m: 0.0066
lights:
- kind: window
  position: [1.2, 0.4, 1.5]
  intensity: 0.6
  sets: [day]
- kind: window
  position: [3.6, 0.4, 1.5]
  intensity: 0.6
  sets: [day]
- kind: window
  position: [0.4, 6.1, 1.5]
  intensity: 0.6
  sets: [day]
- kind: window
  position: [1.4, 7.4, 1.5]
  intensity: 0.54
  sets: [day]
- kind: window
  position: [6.2, 0.4, 1.5]
  intensity: 0.54
  sets: [day]
- kind: window
  position: [8.9, 0.4, 1.5]
  intensity: 0.6
  sets: [day]
- kind: window
  position: [10.0, 2.2, 1.5]
  intensity: 0.6
  sets: [day]
- kind: window
  position: [8.6, 7.4, 1.5]
  intensity: 0.6
  sets: [day]
- kind: window
  position: [10.0, 6.8, 1.5]
  intensity: 0.48
  sets: [day]
- kind: lamp
  position: [1.6, 1.8, 2.4]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [3.8, 2.6, 2.4]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [1.4, 6.3, 2.4]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [6.2, 2.2, 2.4]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [8.9, 2.2, 2.4]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [4.6, 5.1, 2.4]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [8.6, 5.1, 2.4]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [4.2, 6.8, 2.4]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [6.2, 6.8, 2.4]
  intensity: 3.0
  sets: [day, night]
- kind: lamp
  position: [8.6, 6.8, 2.4]
  intensity: 3.0
  sets: [day, night]
rooms:
- name: living
  label: living room
  polygon:
  - [5.0, 4.4]
  - [2.8, 4.4]
  - [2.8, 7.8]
  - [0.0, 7.8]
  - [0.0, 0.0]
  - [5.0, 0.0]
- name: kitchen
  label: kitchen
  polygon:
  - [7.4, 0.0]
  - [7.4, 4.4]
  - [5.0, 4.4]
  - [5.0, 0.0]
- name: bedroom
  label: bedroom
  polygon:
  - [10.4, 0.0]
  - [10.4, 4.4]
  - [7.4, 4.4]
  - [7.4, 0.0]
- name: hall
  label: hall
  polygon:
  - [10.4, 4.4]
  - [10.4, 5.8]
  - [2.8, 5.8]
  - [2.8, 4.4]
- name: bathroom
  label: bathroom
  polygon:
  - [5.6, 5.8]
  - [5.6, 7.8]
  - [2.8, 7.8]
  - [2.8, 5.8]
- name: wc
  label: wc
  polygon:
  - [6.8, 5.8]
  - [6.8, 7.8]
  - [5.6, 7.8]
  - [5.6, 5.8]
- name: study
  label: study
  polygon:
  - [10.4, 5.8]
  - [10.4, 7.8]
  - [6.8, 7.8]
  - [6.8, 5.8]
