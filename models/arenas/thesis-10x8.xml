<!-- The thesis's map (Figures 15 and 16): 10 rows x 8 columns of 0.5 m squares, grid lines on the floor, walls around it. Centred on the origin.
     Conventions (see models/garcia.xml and src/maps/grid.h): world x East, y North, z up.
     Ground geoms (floors, table tops) have conaffinity 3 so the robots' wheels touch them;
     walls and obstacles have contype/conaffinity 1; grid lines are group-2 decoration.
     garcia_grid = rows cols square_m x0 y0 z0, (x0, y0) the north-west corner of cell (0, 0),
     z0 the height of the surface the cells lie on. -->
<mujoco model="thesis-10x8">
  <custom>
    <numeric name="garcia_grid" data="10 8 0.5 -2.0 2.5 0"/>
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
    <geom name="floor" type="plane" pos="0.0000 0.0000 0" size="3.0000 3.5000 0.1" contype="1" conaffinity="3" material="arena_floor"/>
    <geom name="row_line_0" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 2.5000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_1" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 2.0000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_2" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 1.5000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_3" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 1.0000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_4" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 0.5000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_5" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 0.0000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_6" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 -0.5000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_7" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 -1.0000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_8" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 -1.5000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_9" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 -2.0000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_10" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 -2.5000 0.0005" size="2.0050 0.005 0.0005" material="arena_line"/>
    <geom name="col_line_0" type="box" group="2" contype="0" conaffinity="0" pos="-2.0000 0.0000 0.0005" size="0.005 2.5050 0.0005" material="arena_line"/>
    <geom name="col_line_1" type="box" group="2" contype="0" conaffinity="0" pos="-1.5000 0.0000 0.0005" size="0.005 2.5050 0.0005" material="arena_line"/>
    <geom name="col_line_2" type="box" group="2" contype="0" conaffinity="0" pos="-1.0000 0.0000 0.0005" size="0.005 2.5050 0.0005" material="arena_line"/>
    <geom name="col_line_3" type="box" group="2" contype="0" conaffinity="0" pos="-0.5000 0.0000 0.0005" size="0.005 2.5050 0.0005" material="arena_line"/>
    <geom name="col_line_4" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 0.0000 0.0005" size="0.005 2.5050 0.0005" material="arena_line"/>
    <geom name="col_line_5" type="box" group="2" contype="0" conaffinity="0" pos="0.5000 0.0000 0.0005" size="0.005 2.5050 0.0005" material="arena_line"/>
    <geom name="col_line_6" type="box" group="2" contype="0" conaffinity="0" pos="1.0000 0.0000 0.0005" size="0.005 2.5050 0.0005" material="arena_line"/>
    <geom name="col_line_7" type="box" group="2" contype="0" conaffinity="0" pos="1.5000 0.0000 0.0005" size="0.005 2.5050 0.0005" material="arena_line"/>
    <geom name="col_line_8" type="box" group="2" contype="0" conaffinity="0" pos="2.0000 0.0000 0.0005" size="0.005 2.5050 0.0005" material="arena_line"/>
    <geom name="wall_north" type="box" pos="0.0000 2.5250 0.1500" size="2.0500 0.025 0.15" material="arena_wall"/>
    <geom name="wall_south" type="box" pos="0.0000 -2.5250 0.1500" size="2.0500 0.025 0.15" material="arena_wall"/>
    <geom name="wall_west" type="box" pos="-2.0250 0.0000 0.1500" size="0.025 2.5000 0.15" material="arena_wall"/>
    <geom name="wall_east" type="box" pos="2.0250 0.0000 0.1500" size="0.025 2.5000 0.15" material="arena_wall"/>
  </worldbody>
</mujoco>
