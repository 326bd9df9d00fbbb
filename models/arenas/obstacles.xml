<!-- Walls and boxes for range-finder tests: 8 x 8 cells of 0.5 m (4 m x 4 m) with surrounding walls, an inner wall, two boxes, two pillars and a ball. Cells (row, col) a robot cannot stand on (its occupancy map, 0.03 m margin): box_a (2,2); box_b (4,5)-(5,6); inner_wall (0,4)-(2,4); pillar_a (6,1); pillar_b (6,5) and (7,5); ball (4,3).
     Conventions (see models/garcia.xml and src/maps/grid.h): world x East, y North, z up.
     Ground geoms (floors, table tops) have conaffinity 3 so the robots' wheels touch them;
     walls and obstacles have contype/conaffinity 1; grid lines are group-2 decoration.
     garcia_grid = rows cols square_m x0 y0 z0, (x0, y0) the north-west corner of cell (0, 0),
     z0 the height of the surface the cells lie on. -->
<mujoco model="obstacles">
  <custom>
    <numeric name="garcia_grid" data="8 8 0.5 -2.0 2.0 0"/>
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
    <light name="sun" directional="true" pos="0 0 6" dir="0 0 -1" diffuse="0.5 0.5 0.5"/>
    <geom name="floor" type="plane" pos="0.0000 0.0000 0" size="3.0000 3.0000 0.1" contype="1" conaffinity="3" material="arena_floor"/>
    <geom name="row_line_0" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 2.0000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_1" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 1.5000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_2" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 1.0000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_3" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 0.5000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_4" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 0.0000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_5" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 -0.5000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_6" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 -1.0000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_7" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 -1.5000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_8" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 -2.0000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="col_line_0" type="box" group="2" contype="0" conaffinity="0" pos="-2.0000 0.0000 0.0005" size="0.005 2.0050 0.0005" material="arena_line"/>
    <geom name="col_line_1" type="box" group="2" contype="0" conaffinity="0" pos="-1.5000 0.0000 0.0005" size="0.005 2.0050 0.0005" material="arena_line"/>
    <geom name="col_line_2" type="box" group="2" contype="0" conaffinity="0" pos="-1.0000 0.0000 0.0005" size="0.005 2.0050 0.0005" material="arena_line"/>
    <geom name="col_line_3" type="box" group="2" contype="0" conaffinity="0" pos="-0.5000 0.0000 0.0005" size="0.005 2.0050 0.0005" material="arena_line"/>
    <geom name="col_line_4" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 0.0000 0.0005" size="0.005 2.0050 0.0005" material="arena_line"/>
    <geom name="col_line_5" type="box" group="2" contype="0" conaffinity="0" pos="0.5000 0.0000 0.0005" size="0.005 2.0050 0.0005" material="arena_line"/>
    <geom name="col_line_6" type="box" group="2" contype="0" conaffinity="0" pos="1.0000 0.0000 0.0005" size="0.005 2.0050 0.0005" material="arena_line"/>
    <geom name="col_line_7" type="box" group="2" contype="0" conaffinity="0" pos="1.5000 0.0000 0.0005" size="0.005 2.0050 0.0005" material="arena_line"/>
    <geom name="col_line_8" type="box" group="2" contype="0" conaffinity="0" pos="2.0000 0.0000 0.0005" size="0.005 2.0050 0.0005" material="arena_line"/>
    <geom name="wall_north" type="box" pos="0.0000 2.0250 0.1500" size="2.0500 0.025 0.15" material="arena_wall"/>
    <geom name="wall_south" type="box" pos="0.0000 -2.0250 0.1500" size="2.0500 0.025 0.15" material="arena_wall"/>
    <geom name="wall_west" type="box" pos="-2.0250 0.0000 0.1500" size="0.025 2.0000 0.15" material="arena_wall"/>
    <geom name="wall_east" type="box" pos="2.0250 0.0000 0.1500" size="0.025 2.0000 0.15" material="arena_wall"/>
    <geom name="box_a" type="box" pos="-0.75 0.75 0.15" size="0.25 0.25 0.15" material="arena_box"/>
    <geom name="box_b" type="box" pos="1.0 -0.5 0.15" size="0.5 0.1 0.15" material="arena_box"/>
    <geom name="inner_wall" type="box" pos="0.25 1.25 0.15" size="0.02 0.75 0.15" material="arena_wall"/>
    <geom name="pillar_a" type="cylinder" pos="-1.25 -1.25 0.15" size="0.1 0.15" material="arena_box"/>
    <geom name="pillar_b" type="cylinder" pos="0.75 -1.5 0.15" size="0.15 0.15" material="arena_box"/>
    <geom name="ball" type="sphere" pos="-0.25 -0.25 0.1" size="0.1" material="arena_box"/>
  </worldbody>
</mujoco>
