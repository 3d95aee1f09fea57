format_version: 1
name: sim4
description: 'Sim4 after Table 5.8: 5 rooms in an L-shaped flat, medium-contrast frames (lighter paint
  than the walls), big windows and weak lamps; wide doorway to the kitchen.'
ceiling_height_m: 2.55
passage_contrast: medium
lighting: exterior
ceiling: {material: ordinary, appearance: ceiling, color: 0.9}
floor: {material: ordinary, appearance: parquet, color: 0.5}
home: {x: 4.25, y: 4.8, theta: 0.0}
walls:
- start: [5.32, -0.24]
  end: [5.32, 3.9]
  thickness_m: 0.24
  height_m: 2.55
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [-0.24, -0.12]
  end: [5.44, -0.12]
  thickness_m: 0.24
  height_m: 2.55
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [7.92, 3.66]
  end: [7.92, 7.64]
  thickness_m: 0.24
  height_m: 2.55
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [5.2, 3.78]
  end: [8.04, 3.78]
  thickness_m: 0.24
  height_m: 2.55
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [8.04, 7.52]
  end: [-0.24, 7.52]
  thickness_m: 0.24
  height_m: 2.55
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [-0.12, 7.64]
  end: [-0.12, -0.24]
  thickness_m: 0.24
  height_m: 2.55
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [3.3, 3.85]
  end: [3.3, 7.45]
  thickness_m: 0.1
  height_m: 2.55
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [5.2, 3.85]
  end: [5.2, 5.95]
  thickness_m: 0.1
  height_m: 2.55
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [3.35, 3.9]
  end: [-0.05, 3.9]
  thickness_m: 0.1
  height_m: 2.55
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [5.25, 3.9]
  end: [3.25, 3.9]
  thickness_m: 0.1
  height_m: 2.55
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [5.2, 5.85]
  end: [5.2, 7.45]
  thickness_m: 0.1
  height_m: 2.55
  surface: {material: ordinary, appearance: paint, color: 0.7}
- start: [7.85, 5.9]
  end: [5.15, 5.9]
  thickness_m: 0.1
  height_m: 2.55
  surface: {material: ordinary, appearance: paint, color: 0.7}
openings:
- start: [3.85, 3.9]
  end: [4.65, 3.9]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.95}
- start: [1.0, 3.9]
  end: [1.8, 3.9]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.95}
- start: [3.3, 4.6]
  end: [3.3, 5.4]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.95}
- start: [5.2, 4.1]
  end: [5.2, 5.7]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.95}
- start: [5.2, 6.25]
  end: [5.2, 7.05]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.95}
windows:
- start: [0.5, -0.12]
  end: [2.7, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [3.3, -0.12]
  end: [4.9, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [-0.12, 1.2]
  end: [-0.12, 2.8]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [5.32, 1.3]
  end: [5.32, 2.7]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [5.8, 3.78]
  end: [7.2, 3.78]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [7.92, 4.3]
  end: [7.92, 5.5]
  sill_height_m: 1.05
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [-0.12, 5.4]
  end: [-0.12, 6.6]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [6.1, 7.52]
  end: [6.9, 7.52]
  sill_height_m: 1.3
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
furniture:
- kind: sofa
  label: sofa
  parts:
  - center: [0.075, 2.675]
    size: [0.05, 0.05]
    yaw_rad: -1.570796
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.075, 0.725]
    size: [0.05, 0.05]
    yaw_rad: -1.570796
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.925, 0.725]
    size: [0.05, 0.05]
    yaw_rad: -1.570796
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.925, 2.675]
    size: [0.05, 0.05]
    yaw_rad: -1.570796
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.5, 1.7]
    size: [2.0, 0.9]
    yaw_rad: -1.570796
    z: [0.06, 0.44]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.15, 1.7]
    size: [2.0, 0.2]
    yaw_rad: -1.570796
    z: [0.06, 0.85]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.5, 2.6]
    size: [0.2, 0.9]
    yaw_rad: -1.570796
    z: [0.06, 0.62]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.5, 0.8]
    size: [0.2, 0.9]
    yaw_rad: -1.570796
    z: [0.06, 0.62]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
- kind: table
  label: coffee table
  parts:
  - center: [1.325, 1.225]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.875, 1.225]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.875, 2.175]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.325, 2.175]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.6, 1.7]
    size: [0.6, 1.0]
    yaw_rad: 0.0
    z: [0.42, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: table
  label: dining table
  parts:
  - center: [3.125, 1.225]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [4.275, 1.225]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [4.275, 1.975]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [3.125, 1.975]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [3.7, 1.6]
    size: [1.2, 0.8]
    yaw_rad: 0.0
    z: [0.72, 0.75]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [2.6875, 1.4075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.0725, 1.4075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.0725, 1.7925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.6875, 1.7925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.88, 1.6]
    size: [0.42, 0.42]
    yaw_rad: 0.0
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.69, 1.6]
    size: [0.04, 0.42]
    yaw_rad: 0.0
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [4.7125, 1.7925]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.3275, 1.7925]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.3275, 1.4075]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.7125, 1.4075]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.52, 1.6]
    size: [0.42, 0.42]
    yaw_rad: 3.141593
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.71, 1.6]
    size: [0.04, 0.42]
    yaw_rad: 3.141593
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [3.5075, 2.5725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.5075, 2.1875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.8925, 2.1875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.8925, 2.5725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.7, 2.38]
    size: [0.42, 0.42]
    yaw_rad: -1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.7, 2.57]
    size: [0.04, 0.42]
    yaw_rad: -1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [3.8925, 0.6275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.8925, 1.0125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.5075, 1.0125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.5075, 0.6275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.7, 0.82]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.7, 0.63]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [3.14, 3.67]
    size: [0.02, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.26, 3.67]
    size: [0.02, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.7, 3.84]
    size: [0.9, 0.01]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.7, 3.67]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.7, 3.67]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.7, 3.67]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.7, 3.67]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.7, 3.67]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: bed
  label: bed
  parts:
  - center: [1.03, 7.32]
    size: [0.06, 0.06]
    yaw_rad: -1.570796
    z: [0.0, 0.05]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.03, 5.38]
    size: [0.06, 0.06]
    yaw_rad: -1.570796
    z: [0.0, 0.05]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.37, 5.38]
    size: [0.06, 0.06]
    yaw_rad: -1.570796
    z: [0.0, 0.05]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.37, 7.32]
    size: [0.06, 0.06]
    yaw_rad: -1.570796
    z: [0.0, 0.05]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.7, 6.35]
    size: [2.0, 1.4]
    yaw_rad: -1.570796
    z: [0.05, 0.4]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [1.7, 7.32]
    size: [0.06, 1.4]
    yaw_rad: -1.570796
    z: [0.05, 0.95]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: closet
  label: wardrobe
  parts:
  - center: [0.35, 4.55]
    size: [1.2, 0.6]
    yaw_rad: 1.570796
    z: [0.0, 2.1]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: box
  label: velvet curtain
  parts:
  - center: [0.12, 5.3]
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
- kind: closet
  label: coat closet
  parts:
  - center: [3.6, 6.6]
    size: [1.2, 0.5]
    yaw_rad: 1.570796
    z: [0.0, 2.0]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: counter
  label: counter
  parts:
  - center: [6.75, 5.55]
    size: [2.0, 0.6]
    yaw_rad: 0.0
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: counter
  label: counter
  parts:
  - center: [7.45, 4.6]
    size: [1.3, 0.6]
    yaw_rad: 1.570796
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: box
  label: glass shower partition
  parts:
  - center: [6.9, 6.975]
    size: [0.75, 0.02]
    yaw_rad: 1.570796
    z: [0.0, 2.0]
    surface: {material: glass, appearance: glass, color: 0.1}
- kind: toilet
  label: toilet
  parts:
  - center: [5.75, 6.28]
    size: [0.4, 0.65]
    yaw_rad: 0.0
    z: [0.0, 0.4]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: basin
  label: basin
  parts:
  - center: [6.5, 7.175]
    size: [0.6, 0.45]
    yaw_rad: 0.0
    z: [0.0, 0.85]
    surface: {material: ordinary, appearance: wood, color: 0.45}
floor_features:
- kind: threshold
  polygon:
  - [5.26, 6.25]
  - [5.26, 7.05]
  - [5.14, 7.05]
  - [5.14, 6.25]
  height_m: 0.0053
- kind: carpet
  polygon:
  - [4.7, 0.7]
  - [4.7, 2.5]
  - [2.7, 2.5]
  - [2.7, 0.7]
  height_m: 0.0062
- kind: carpet
  polygon:
  - [2.5, 4.3]
  - [2.5, 5.2]
  - [0.9, 5.2]
  - [0.9, 4.3]
  height_m: 0.0044
lights:
- kind: window
  position: [1.6, 0.4, 1.5]
  intensity: 6.6
  sets: [day]
- kind: window
  position: [4.1, 0.4, 1.5]
  intensity: 4.8
  sets: [day]
- kind: window
  position: [0.4, 2.0, 1.5]
  intensity: 4.8
  sets: [day]
- kind: window
  position: [4.8, 2.0, 1.5]
  intensity: 4.2
  sets: [day]
- kind: window
  position: [6.5, 4.3, 1.5]
  intensity: 4.2
  sets: [day]
- kind: window
  position: [7.4, 4.9, 1.575]
  intensity: 3.15
  sets: [day]
- kind: window
  position: [0.4, 6.0, 1.5]
  intensity: 3.6
  sets: [day]
- kind: window
  position: [6.5, 7.0, 1.7]
  intensity: 1.6
  sets: [day]
- kind: lamp
  position: [1.6, 1.9, 2.5]
  intensity: 0.6
  sets: [night]
- kind: lamp
  position: [3.7, 1.9, 2.5]
  intensity: 0.6
  sets: [night]
- kind: lamp
  position: [1.65, 5.65, 2.5]
  intensity: 0.6
  sets: [night]
- kind: lamp
  position: [4.25, 5.65, 2.5]
  intensity: 0.6
  sets: [night]
- kind: lamp
  position: [6.5, 4.9, 2.5]
  intensity: 0.6
  sets: [night]
- kind: lamp
  position: [6.5, 6.65, 2.5]
  intensity: 0.6
  sets: [night]
rooms:
- name: living
  label: living room
  polygon:
  - [5.2, 0.0]
  - [5.2, 3.9]
  - [0.0, 3.9]
  - [0.0, 0.0]
- name: bedroom
  label: bedroom
  polygon:
  - [3.3, 3.9]
  - [3.3, 7.4]
  - [0.0, 7.4]
  - [0.0, 3.9]
- name: hall
  label: hall
  polygon:
  - [5.2, 3.9]
  - [5.2, 7.4]
  - [3.3, 7.4]
  - [3.3, 3.9]
- name: kitchen
  label: kitchen
  polygon:
  - [7.8, 3.9]
  - [7.8, 5.9]
  - [5.2, 5.9]
  - [5.2, 3.9]
- name: bathroom
  label: bathroom
  polygon:
  - [7.8, 5.9]
  - [7.8, 7.4]
  - [5.2, 7.4]
  - [5.2, 5.9]
