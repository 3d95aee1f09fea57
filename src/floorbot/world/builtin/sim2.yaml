format_version: 1
name: sim2
description: 'Sim2 after Table 5.8: 9 rooms, low-contrast door frames wallpapered like the walls, mixed
  window and lamp light; wide doorway between living room and kitchen.'
ceiling_height_m: 2.6
passage_contrast: low
lighting: mixed
ceiling: {material: ordinary, appearance: ceiling, color: 0.9}
floor: {material: ordinary, appearance: laminate, color: 0.5}
home: {x: 6.5, y: 5.1, theta: 0.0}
walls:
- start: [12.12, -0.24]
  end: [12.12, 8.84]
  thickness_m: 0.24
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [-0.24, -0.12]
  end: [12.24, -0.12]
  thickness_m: 0.24
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [12.24, 8.72]
  end: [-0.24, 8.72]
  thickness_m: 0.24
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [-0.12, 8.84]
  end: [-0.12, -0.24]
  thickness_m: 0.24
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [5.4, -0.05]
  end: [5.4, 4.45]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [8.0, -0.05]
  end: [8.0, 4.45]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [3.6, 4.35]
  end: [3.6, 8.65]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [9.2, 4.35]
  end: [9.2, 5.85]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [3.65, 4.4]
  end: [-0.05, 4.4]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [5.45, 4.4]
  end: [3.55, 4.4]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [8.05, 4.4]
  end: [5.35, 4.4]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [9.25, 4.4]
  end: [7.95, 4.4]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [12.05, 4.4]
  end: [9.15, 4.4]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [5.0, 5.75]
  end: [5.0, 8.65]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [7.6, 5.75]
  end: [7.6, 7.25]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [9.2, 5.75]
  end: [9.2, 7.25]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [7.65, 5.8]
  end: [4.95, 5.8]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [9.25, 5.8]
  end: [7.55, 5.8]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [7.6, 7.15]
  end: [7.6, 8.65]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [9.2, 7.15]
  end: [9.2, 8.65]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [9.25, 7.2]
  end: [7.55, 7.2]
  thickness_m: 0.1
  height_m: 2.6
  surface: {material: ordinary, appearance: wallpaper, color: 0.65}
openings:
- start: [5.4, 1.2]
  end: [5.4, 3.0]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [4.0, 4.4]
  end: [4.8, 4.4]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [6.3, 4.4]
  end: [7.1, 4.4]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [8.2, 4.4]
  end: [9.0, 4.4]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [3.6, 4.7]
  end: [3.6, 5.5]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [5.0, 6.6]
  end: [5.0, 7.4]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [8.0, 5.8]
  end: [8.8, 5.8]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [9.2, 4.7]
  end: [9.2, 5.5]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wallpaper, color: 0.65}
- start: [9.2, 7.5]
  end: [9.2, 8.3]
  kind: door
  lintel_height_m: 2.0
  thickness_m: 0.12
  frame: {material: ordinary, appearance: wallpaper, color: 0.65}
windows:
- start: [0.7, -0.12]
  end: [2.1, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [3.1, -0.12]
  end: [4.5, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [-0.12, 1.5]
  end: [-0.12, 2.9]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [6.1, -0.12]
  end: [7.3, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [9.2, -0.12]
  end: [10.8, -0.12]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [12.12, 3.1]
  end: [12.12, 4.3]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [-0.12, 5.8]
  end: [-0.12, 7.2]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [1.1, 8.72]
  end: [2.5, 8.72]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [12.12, 5.8]
  end: [12.12, 7.2]
  sill_height_m: 0.9
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
- start: [5.9, 8.72]
  end: [6.7, 8.72]
  sill_height_m: 1.3
  top_height_m: 2.1
  pane: {material: glass, appearance: sky, color: 0.7}
furniture:
- kind: sofa
  label: velvet sofa
  parts:
  - center: [2.575, 4.325]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.06]
    surface: {material: velvet, appearance: velvet, color: 0.12}
  - center: [0.425, 4.325]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.06]
    surface: {material: velvet, appearance: velvet, color: 0.12}
  - center: [0.425, 3.475]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.06]
    surface: {material: velvet, appearance: velvet, color: 0.12}
  - center: [2.575, 3.475]
    size: [0.05, 0.05]
    yaw_rad: 3.141593
    z: [0.0, 0.06]
    surface: {material: velvet, appearance: velvet, color: 0.12}
  - center: [1.5, 3.9]
    size: [2.2, 0.9]
    yaw_rad: 3.141593
    z: [0.06, 0.44]
    surface: {material: velvet, appearance: velvet, color: 0.12}
  - center: [1.5, 4.25]
    size: [2.2, 0.2]
    yaw_rad: 3.141593
    z: [0.06, 0.85]
    surface: {material: velvet, appearance: velvet, color: 0.12}
  - center: [2.5, 3.9]
    size: [0.2, 0.9]
    yaw_rad: 3.141593
    z: [0.06, 0.62]
    surface: {material: velvet, appearance: velvet, color: 0.12}
  - center: [0.5, 3.9]
    size: [0.2, 0.9]
    yaw_rad: 3.141593
    z: [0.06, 0.62]
    surface: {material: velvet, appearance: velvet, color: 0.12}
- kind: table
  label: coffee table
  parts:
  - center: [1.025, 2.325]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.975, 2.325]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.975, 2.875]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.025, 2.875]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.42]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.5, 2.6]
    size: [1.0, 0.6]
    yaw_rad: 0.0
    z: [0.42, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: tv cabinet
  parts:
  - center: [1.5, 0.28]
    size: [1.6, 0.45]
    yaw_rad: 0.0
    z: [0.0, 0.5]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: table
  label: dining table
  parts:
  - center: [3.225, 1.175]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.575, 1.175]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.575, 2.025]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.225, 2.025]
    size: [0.05, 0.05]
    yaw_rad: 0.0
    z: [0.0, 0.72]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.9, 1.6]
    size: [1.4, 0.9]
    yaw_rad: 0.0
    z: [0.72, 0.75]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [3.7425, 0.7275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.7425, 1.1125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.3575, 1.1125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.3575, 0.7275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.55, 0.92]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.55, 0.73]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [3.3575, 2.4725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.3575, 2.0875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.7425, 2.0875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.7425, 2.4725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.55, 2.28]
    size: [0.42, 0.42]
    yaw_rad: -1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.55, 2.47]
    size: [0.04, 0.42]
    yaw_rad: -1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [4.4425, 0.7275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.4425, 1.1125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.0575, 1.1125]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.0575, 0.7275]
    size: [0.035, 0.035]
    yaw_rad: 1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.25, 0.92]
    size: [0.42, 0.42]
    yaw_rad: 1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.25, 0.73]
    size: [0.04, 0.42]
    yaw_rad: 1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [4.0575, 2.4725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.0575, 2.0875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.4425, 2.0875]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.4425, 2.4725]
    size: [0.035, 0.035]
    yaw_rad: -1.570796
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.25, 2.28]
    size: [0.42, 0.42]
    yaw_rad: -1.570796
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [4.25, 2.47]
    size: [0.04, 0.42]
    yaw_rad: -1.570796
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [3.64, 4.17]
    size: [0.02, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.76, 4.17]
    size: [0.02, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.2, 4.34]
    size: [0.9, 0.01]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.2, 4.17]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.2, 4.17]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.2, 4.17]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.2, 4.17]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.2, 4.17]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: counter
  label: counter
  parts:
  - center: [6.4, 0.35]
    size: [1.9, 0.6]
    yaw_rad: 0.0
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: counter
  label: counter
  parts:
  - center: [7.65, 2.0]
    size: [3.0, 0.6]
    yaw_rad: 1.570796
    z: [0.0, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: fridge
  parts:
  - center: [7.62, 3.85]
    size: [0.6, 0.65]
    yaw_rad: 1.570796
    z: [0.0, 1.8]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: bed
  label: bed
  parts:
  - center: [11.92, 2.97]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.05]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.98, 2.97]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.05]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [9.98, 1.43]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.05]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.92, 1.43]
    size: [0.06, 0.06]
    yaw_rad: 3.141593
    z: [0.0, 0.05]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.95, 2.2]
    size: [2.0, 1.6]
    yaw_rad: 3.141593
    z: [0.05, 0.4]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [11.92, 2.2]
    size: [0.06, 1.6]
    yaw_rad: 3.141593
    z: [0.05, 0.95]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: closet
  label: wardrobe
  parts:
  - center: [10.6, 4.05]
    size: [2.0, 0.6]
    yaw_rad: 0.0
    z: [0.0, 2.1]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: nightstand
  parts:
  - center: [11.72, 1.12]
    size: [0.4, 0.45]
    yaw_rad: 0.0
    z: [0.0, 0.5]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: bed
  label: single bed
  parts:
  - center: [0.13, 7.68]
    size: [0.06, 0.06]
    yaw_rad: 0.0
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.07, 7.68]
    size: [0.06, 0.06]
    yaw_rad: 0.0
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [2.07, 8.52]
    size: [0.06, 0.06]
    yaw_rad: 0.0
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.13, 8.52]
    size: [0.06, 0.06]
    yaw_rad: 0.0
    z: [0.0, 0.12]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.1, 8.1]
    size: [2.0, 0.9]
    yaw_rad: 0.0
    z: [0.12, 0.47]
    surface: {material: ordinary, appearance: fabric, color: 0.35}
  - center: [0.13, 8.1]
    size: [0.06, 0.9]
    yaw_rad: 0.0
    z: [0.12, 0.95]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: desk
  label: desk
  parts:
  - center: [0.675, 5.025]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.675, 6.175]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.125, 6.175]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.125, 5.025]
    size: [0.05, 0.05]
    yaw_rad: 1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.4, 5.6]
    size: [1.2, 0.6]
    yaw_rad: 1.570796
    z: [0.71, 0.74]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.4, 5.99]
    size: [0.42, 0.54]
    yaw_rad: 1.570796
    z: [0.0, 0.7]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [1.1925, 5.7925]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.8075, 5.7925]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [0.8075, 5.4075]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.1925, 5.4075]
    size: [0.035, 0.035]
    yaw_rad: 3.141593
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.0, 5.6]
    size: [0.42, 0.42]
    yaw_rad: 3.141593
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [1.19, 5.6]
    size: [0.04, 0.42]
    yaw_rad: 3.141593
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [3.375, 6.76]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.375, 7.64]
    size: [0.02, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.545, 7.2]
    size: [0.9, 0.01]
    yaw_rad: 1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.375, 7.2]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.375, 7.2]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.375, 7.2]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.375, 7.2]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [3.375, 7.2]
    size: [0.9, 0.35]
    yaw_rad: 1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: closet
  label: coat closet
  parts:
  - center: [4.65, 8.0]
    size: [0.9, 0.6]
    yaw_rad: 1.570796
    z: [0.0, 2.1]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: cabinet
  label: shoe cabinet
  parts:
  - center: [3.8, 7.0]
    size: [0.8, 0.3]
    yaw_rad: 1.570796
    z: [0.0, 1.0]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: bathtub
  label: bathtub
  parts:
  - center: [6.3, 8.175]
    size: [1.7, 0.75]
    yaw_rad: 0.0
    z: [0.0, 0.55]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: box
  label: glass shower partition
  parts:
  - center: [6.65, 6.35]
    size: [1.0, 0.02]
    yaw_rad: 1.570796
    z: [0.0, 2.0]
    surface: {material: glass, appearance: glass, color: 0.1}
- kind: basin
  label: basin
  parts:
  - center: [5.7, 6.08]
    size: [0.6, 0.45]
    yaw_rad: 0.0
    z: [0.0, 0.85]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: toilet
  label: toilet
  parts:
  - center: [8.4, 6.82]
    size: [0.4, 0.65]
    yaw_rad: 0.0
    z: [0.0, 0.4]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: basin
  label: basin
  parts:
  - center: [7.82, 6.2]
    size: [0.4, 0.3]
    yaw_rad: 1.570796
    z: [0.0, 0.85]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: storage shelf
  parts:
  - center: [7.83, 8.49]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.83, 7.31]
    size: [0.02, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.66, 7.9]
    size: [1.2, 0.01]
    yaw_rad: -1.570796
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.83, 7.9]
    size: [1.2, 0.35]
    yaw_rad: -1.570796
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.83, 7.9]
    size: [1.2, 0.35]
    yaw_rad: -1.570796
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.83, 7.9]
    size: [1.2, 0.35]
    yaw_rad: -1.570796
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.83, 7.9]
    size: [1.2, 0.35]
    yaw_rad: -1.570796
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [7.83, 7.9]
    size: [1.2, 0.35]
    yaw_rad: -1.570796
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: desk
  label: desk
  parts:
  - center: [11.275, 7.175]
    size: [0.05, 0.05]
    yaw_rad: -1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.275, 5.825]
    size: [0.05, 0.05]
    yaw_rad: -1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.925, 5.825]
    size: [0.05, 0.05]
    yaw_rad: -1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.925, 7.175]
    size: [0.05, 0.05]
    yaw_rad: -1.570796
    z: [0.0, 0.71]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.6, 6.5]
    size: [1.4, 0.7]
    yaw_rad: -1.570796
    z: [0.71, 0.74]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.6, 6.025]
    size: [0.45, 0.63]
    yaw_rad: -1.570796
    z: [0.0, 0.7]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: chair
  label: chair
  parts:
  - center: [10.6575, 6.3075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.0425, 6.3075]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.0425, 6.6925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.6575, 6.6925]
    size: [0.035, 0.035]
    yaw_rad: 0.0
    z: [0.0, 0.41]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.85, 6.5]
    size: [0.42, 0.42]
    yaw_rad: 0.0
    z: [0.41, 0.45]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.66, 6.5]
    size: [0.04, 0.42]
    yaw_rad: 0.0
    z: [0.45, 0.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [11.04, 8.37]
    size: [0.02, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.16, 8.37]
    size: [0.02, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.6, 8.54]
    size: [0.9, 0.01]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.6, 8.37]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.6, 8.37]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.6, 8.37]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.6, 8.37]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [10.6, 8.37]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
- kind: shelf
  label: shelf
  parts:
  - center: [11.94, 8.37]
    size: [0.02, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.06, 8.37]
    size: [0.02, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.5, 8.54]
    size: [0.9, 0.01]
    yaw_rad: 3.141593
    z: [0.0, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.5, 8.37]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.0, 0.02]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.5, 8.37]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.47, 0.49]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.5, 8.37]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [0.94, 0.96]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.5, 8.37]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [1.41, 1.43]
    surface: {material: ordinary, appearance: wood, color: 0.45}
  - center: [11.5, 8.37]
    size: [0.9, 0.35]
    yaw_rad: 3.141593
    z: [1.88, 1.9]
    surface: {material: ordinary, appearance: wood, color: 0.45}
floor_features:
- kind: threshold
  polygon:
  - [5.06, 6.6]
  - [5.06, 7.4]
  - [4.94, 7.4]
  - [4.94, 6.6]
  height_m: 0.0053
- kind: threshold
  polygon:
  - [8.8, 5.74]
  - [8.8, 5.86]
  - [8.0, 5.86]
  - [8.0, 5.74]
  height_m: 0.0053
- kind: carpet
  polygon:
  - [2.6, 1.2]
  - [2.6, 3.2]
  - [0.6, 3.2]
  - [0.6, 1.2]
  height_m: 0.0074
- kind: carpet
  polygon:
  - [9.8, 1.0]
  - [9.8, 3.4]
  - [8.6, 3.4]
  - [8.6, 1.0]
  height_m: 0.0048
- kind: carpet
  polygon:
  - [10.6, 5.5]
  - [10.6, 7.5]
  - [9.8, 7.5]
  - [9.8, 5.5]
  height_m: 0.005
lights:
- kind: window
  position: [1.4, 0.4, 1.5]
  intensity: 1.176
  sets: [day]
- kind: window
  position: [3.8, 0.4, 1.5]
  intensity: 1.176
  sets: [day]
- kind: window
  position: [0.4, 2.2, 1.5]
  intensity: 1.176
  sets: [day]
- kind: window
  position: [6.7, 0.4, 1.5]
  intensity: 1.008
  sets: [day]
- kind: window
  position: [10.0, 0.4, 1.5]
  intensity: 1.344
  sets: [day]
- kind: window
  position: [11.6, 3.7, 1.5]
  intensity: 1.008
  sets: [day]
- kind: window
  position: [0.4, 6.5, 1.5]
  intensity: 1.176
  sets: [day]
- kind: window
  position: [1.8, 8.2, 1.5]
  intensity: 1.176
  sets: [day]
- kind: window
  position: [11.6, 6.5, 1.5]
  intensity: 1.176
  sets: [day]
- kind: window
  position: [6.3, 8.2, 1.7]
  intensity: 0.448
  sets: [day]
- kind: lamp
  position: [1.8, 2.2, 2.55]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [4.0, 2.2, 2.55]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [6.7, 2.2, 2.55]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [10.0, 2.2, 2.55]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [1.8, 6.5, 2.55]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [10.6, 6.5, 2.55]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [6.3, 7.2, 2.55]
  intensity: 1.5
  sets: [night]
- kind: lamp
  position: [4.3, 7.2, 2.55]
  intensity: 1.5
  sets: [day, night]
- kind: lamp
  position: [6.4, 5.1, 2.55]
  intensity: 1.5
  sets: [day, night]
- kind: lamp
  position: [8.4, 6.5, 2.55]
  intensity: 1.5
  sets: [day, night]
- kind: lamp
  position: [8.4, 7.9, 2.55]
  intensity: 1.5
  sets: [day, night]
rooms:
- name: living
  label: living room
  polygon:
  - [5.4, 0.0]
  - [5.4, 4.4]
  - [0.0, 4.4]
  - [0.0, 0.0]
- name: kitchen
  label: kitchen
  polygon:
  - [8.0, 0.0]
  - [8.0, 4.4]
  - [5.4, 4.4]
  - [5.4, 0.0]
- name: bedroom
  label: bedroom
  polygon:
  - [12.0, 0.0]
  - [12.0, 4.4]
  - [8.0, 4.4]
  - [8.0, 0.0]
- name: child
  label: bedroom
  polygon:
  - [3.6, 4.4]
  - [3.6, 8.6]
  - [0.0, 8.6]
  - [0.0, 4.4]
- name: hall
  label: hall
  polygon:
  - [9.2, 5.8]
  - [5.0, 5.8]
  - [5.0, 8.6]
  - [3.6, 8.6]
  - [3.6, 4.4]
  - [9.2, 4.4]
- name: bathroom
  label: bathroom
  polygon:
  - [7.6, 5.8]
  - [7.6, 8.6]
  - [5.0, 8.6]
  - [5.0, 5.8]
- name: wc
  label: wc
  polygon:
  - [9.2, 5.8]
  - [9.2, 7.2]
  - [7.6, 7.2]
  - [7.6, 5.8]
- name: storage
  label: storage
  polygon:
  - [9.2, 7.2]
  - [9.2, 8.6]
  - [7.6, 8.6]
  - [7.6, 7.2]
- name: study
  label: study
  polygon:
  - [12.0, 4.4]
  - [12.0, 8.6]
  - [9.2, 8.6]
  - [9.2, 4.4]
