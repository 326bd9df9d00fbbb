<!-- An open field for scale: 40 x 40 cells of 0.5 m (20 m x 20 m) with surrounding walls; no grid line geoms (they would only cost memory).
     Conventions (see models/garcia.xml and src/maps/grid.h): world x East, y North, z up.
     Ground geoms (floors, table tops) have conaffinity 3 so the robots' wheels touch them;
     walls and obstacles have contype/conaffinity 1; grid lines are group-2 decoration.
     garcia_grid = rows cols square_m x0 y0 z0, (x0, y0) the north-west corner of cell (0, 0),
     z0 the height of the surface the cells lie on. -->
<mujoco model="open-40x40">
  <custom>
    <numeric name="garcia_grid" data="40 40 0.5 -10.0 10.0 0"/>
  </custom>
  <visual>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
    <map znear="0.01"/>
  </visual>
  <asset>
    <material name="arena_floor" rgba="0.78 0.78 0.74 1"/>
    <material name="arena_line" rgba="0.15 0.15 0.15 1"/>
    <material name="arena_wall" rgba="0.45 0.50 0.60 1"/>
    <material name="arena_box" rgba="0.55 0.35 0.25 1"/>
    <material name="arena_table" rgba="0.60 0.45 0.30 1"/>
  </asset>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 20" dir="0 0 -1" diffuse="0.5 0.5 0.5"/>
    <geom name="floor" type="plane" pos="0.0000 0.0000 0" size="11.0000 11.0000 0.1" contype="1" conaffinity="3" material="arena_floor"/>
    <geom name="wall_north" type="box" pos="0.0000 10.0250 0.1500" size="10.0500 0.025 0.15" material="arena_wall"/>
    <geom name="wall_south" type="box" pos="0.0000 -10.0250 0.1500" size="10.0500 0.025 0.15" material="arena_wall"/>
    <geom name="wall_west" type="box" pos="-10.0250 0.0000 0.1500" size="0.025 10.0000 0.15" material="arena_wall"/>
    <geom name="wall_east" type="box" pos="10.0250 0.0000 0.1500" size="0.025 10.0000 0.15" material="arena_wall"/>
  </worldbody>
</mujoco>
