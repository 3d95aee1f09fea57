format_version: 1
name: sim3
description: 'Sim3 after Table 5.8: 5 rooms, low-contrast frames painted like the walls, big windows and
  weak lamps; wide doorway between kitchen and living room.'
ceiling_height_m: 2.5
passage_contrast: low
lighting: exterior
ceiling: {material: ordinary, appearance: ceiling, color: 0.9}
floor: {material: ordinary, appearance: tiles, color: 0.55}
home: {x: 4.2, y: 5.0, theta: -1.570796}
walls:
- start: [8.12, -0.24]
  end: [8.12, 6.84]
  thickness_m: 0.24
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.8}
- start: [-0.24, -0.12]
  end: [8.24, -0.12]
  thickness_m: 0.24
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.8}
- start: [8.24, 6.72]
  end: [-0.24, 6.72]
  thickness_m: 0.24
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.8}
- start: [-0.12, 6.84]
  end: [-0.12, -0.24]
  thickness_m: 0.24
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.8}
- start: [4.2, -0.05]
  end: [4.2, 4.05]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.8}
- start: [3.0, 3.95]
  end: [3.0, 6.65]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.8}
- start: [5.4, 3.95]
  end: [5.4, 6.65]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.8}
- start: [3.05, 4.0]
  end: [-0.05, 4.0]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.8}
- start: [4.25, 4.0]
  end: [2.95, 4.0]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.8}
- start: [5.45, 4.0]
  end: [4.15, 4.0]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.8}
- start: [8.05, 4.0]
  end: [5.35, 4.0]
  thickness_m: 0.1
  height_m: 2.5
  surface: {material: ordinary, appearance: paint, color: 0.8}
openings:
- start: [0.7, 4.0]
  end: [2.1, 4.0]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.8}
- start: [3.2, 4.0]
  end: [4.0, 4.0]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.8}
- start: [4.4, 4.0]
  end: [5.2, 4.0]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.8}
- start: [3.0, 5.0]
  end: [3.0, 5.8]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.8}
- start: [5.4, 5.0]
  end: [5.4, 5.8]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: paint, color: 0.8}
windows:
- start: [0.9, -0.12]
  end: [3.3, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [-0.12, 1.2]
  end: [-0.12, 2.8]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [5.7, -0.12]
  end: [7.3, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [8.12, 2.7]
  end: [8.12, 3.9]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [0.7, 6.72]
  end: [2.3, 6.72]
  sill_height_m: 1.05
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [-0.12, 4.8]
  end: [-0.12, 5.8]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [6.2, 6.72]
  end: [7.2, 6.72]
  sill_height_m: 1.3
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
furniture:
- kind: sofa
  label: sofa
  parts:
  - center: [4.125, 0.625]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [4.125, 2.575]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [3.275, 2.575]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [3.275, 0.625]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.06]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [3.7, 1.6]
    size: [2.0, 0.9]
    yaw_rad: 1.570796
    z: [0.06, 0.44]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [4.05, 1.6]
    size: [2.0, 0.2]
    yaw_rad: 1.570796
    z: [0.06, 0.85]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [3.7, 0.7]
    size: [0.2, 0.9]
    yaw_rad: 1.570796
    z: [0.06, 0.62]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [3.7, 2.5]
    size: [0.2, 0.9]
    yaw_rad: 1.570796
    z: [0.06, 0.62]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
- kind: table
  label: glass coffee table
  parts:
  - center: [2.225, 1.125]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [2.775, 1.125]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [2.775, 2.075]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [2.225, 2.075]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [2.5, 1.6]
    size: [0.6, 1.0]
    yaw_rad: 0.0
    z: [0.42, 0.45]
    surface: {material: glass, appearance: glass, color: 0.1}
- kind: cabinet
  label: tv cabinet
  parts:
  - center: [0.28, 1.0]
    size: [1.2, 0.45]
    yaw_rad: -1.570796
    z: [0.0, 0.5]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [3.04, 3.77]
    size: [0.02, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.16, 3.77]
    size: [0.02, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.6, 3.94]
    size: [0.9, 0.01]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.6, 3.77]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.6, 3.77]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.6, 3.77]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.6, 3.77]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.6, 3.77]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: counter
  label: counter
  parts:
  - center: [1.5, 6.25]
    size: [2.9, 0.6]
    yaw_rad: 0.0
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: table
  label: kitchen table
  parts:
  - center: [0.625, 4.625]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [0.625, 5.375]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [0.075, 5.375]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [0.075, 4.625]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.72]
    surface: {material: chrome, appearance: metal, color: 0.8}
  - center: [0.35, 5.0]
    size: [0.8, 0.6]
    yaw_rad: 1.570796
    z: [0.72, 0.75]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [1.1425, 5.1925]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.7575, 5.1925]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.7575, 4.8075]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.1425, 4.8075]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.95, 5.0]
    size: [0.42, 0.42]
    yaw_rad: 3.141593
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.14, 5.0]
    size: [0.04, 0.42]
    yaw_rad: 3.141593
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [0.5425, 4.1575]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.5425, 4.5425]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.1575, 4.5425]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.1575, 4.1575]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.35, 4.35]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.35, 4.16]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: closet
  label: coat closet
  parts:
  - center: [4.2, 6.3]
    size: [1.2, 0.5]
    yaw_rad: 0.0
    z: [0.0, 2.0]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: bed
  label: bed
  parts:
  - center: [7.92, 2.47]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.98, 2.47]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.98, 1.13]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.92, 1.13]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [6.95, 1.8]
    size: [2.0, 1.4]
    yaw_rad: 3.141593
    z: [0.12, 0.47]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [7.92, 1.8]
    size: [0.06, 1.4]
    yaw_rad: 3.141593
    z: [0.12, 0.95]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: closet
  label: wardrobe
  parts:
  - center: [6.8, 3.65]
    size: [2.0, 0.6]
    yaw_rad: 0.0
    z: [0.0, 2.1]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: desk
  label: desk
  parts:
  - center: [4.425, 0.075]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.375, 0.075]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.375, 0.625]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.425, 0.625]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.9, 0.35]
    size: [1.0, 0.6]
    yaw_rad: 0.0
    z: [0.71, 0.74]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.225, 0.35]
    size: [0.35, 0.54]
    yaw_rad: 0.0
    z: [0.0, 0.7]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [4.7075, 1.1425]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.7075, 0.7575]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.0925, 0.7575]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [5.0925, 1.1425]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.9, 0.95]
    size: [0.42, 0.42]
    yaw_rad: -1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.9, 1.14]
    size: [0.04, 0.42]
    yaw_rad: -1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: box
  label: velvet curtain
  parts:
  - center: [5.6, 0.12]
    size: [0.2, 0.12]
    yaw_rad: 0.0
    z: [0.0, 2.3]
    surface: {material: velvet, appearance: velvet, color: 0.12}
- kind: box
  label: velvet curtain
  parts:
  - center: [7.4, 0.12]
    size: [0.2, 0.12]
    yaw_rad: 0.0
    z: [0.0, 2.3]
    surface: {material: velvet, appearance: velvet, color: 0.12}
- kind: bathtub
  label: bathtub
  parts:
  - center: [7.6, 5.3]
    size: [1.7, 0.75]
    yaw_rad: 1.570796
    z: [0.0, 0.55]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: toilet
  label: toilet
  parts:
  - center: [6.0, 6.25]
    size: [0.4, 0.65]
    yaw_rad: 0.0
    z: [0.0, 0.4]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: basin
  label: basin
  parts:
  - center: [6.3, 4.28]
    size: [0.6, 0.45]
    yaw_rad: 0.0
    z: [0.0, 0.85]
    surface: {material: ordinary, appearance: wood, color: 0.45}
floor_features:
- kind: threshold
  polygon:
  - [5.46, 5.0]
  - [5.46, 5.8]
  - [5.34, 5.8]
  - [5.34, 5.0]
  height_m: 0.0053
- kind: carpet
  polygon:
  - [3.1, 0.8]
  - [3.1, 2.4]
  - [1.4, 2.4]
  - [1.4, 0.8]
  height_m: 0.0055
lights:
- kind: window
  position: [2.1, 0.4, 1.5]
  intensity: 7.2
  sets: [day]
- kind: window
  position: [0.4, 2.0, 1.5]
  intensity: 4.8
  sets: [day]
- kind: window
  position: [6.5, 0.4, 1.5]
  intensity: 4.8
  sets: [day]
- kind: window
  position: [7.6, 3.3, 1.5]
  intensity: 3.6
  sets: [day]
- kind: window
  position: [1.5, 6.2, 1.575]
  intensity: 4.2
  sets: [day]
- kind: window
  position: [0.4, 5.3, 1.5]
  intensity: 3.0
  sets: [day]
- kind: window
  position: [6.7, 6.2, 1.7]
  intensity: 2.0
  sets: [day]
- kind: lamp
  position: [2.1, 2.0, 2.45]
  intensity: 0.6
  sets: [night]
- kind: lamp
  position: [6.1, 2.0, 2.45]
  intensity: 0.6
  sets: [night]
- kind: lamp
  position: [1.5, 5.3, 2.45]
  intensity: 0.6
  sets: [night]
- kind: lamp
  position: [4.2, 5.3, 2.45]
  intensity: 0.6
  sets: [night]
- kind: lamp
  position: [6.7, 5.3, 2.45]
  intensity: 0.6
  sets: [night]
rooms:
- name: living
  label: living room
  polygon:
  - [4.2, 0.0]
  - [4.2, 4.0]
  - [0.0, 4.0]
  - [0.0, 0.0]
- name: bedroom
  label: bedroom
  polygon:
  - [8.0, 0.0]
  - [8.0, 4.0]
  - [4.2, 4.0]
  - [4.2, 0.0]
- name: kitchen
  label: kitchen
  polygon:
  - [3.0, 4.0]
  - [3.0, 6.6]
  - [0.0, 6.6]
  - [0.0, 4.0]
- name: hall
  label: hall
  polygon:
  - [5.4, 4.0]
  - [5.4, 6.6]
  - [3.0, 6.6]
  - [3.0, 4.0]
- name: bathroom
  label: bathroom
  polygon:
  - [8.0, 4.0]
  - [8.0, 6.6]
  - [5.4, 6.6]
  - [5.4, 4.0]
