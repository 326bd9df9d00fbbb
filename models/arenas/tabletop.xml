<!-- A raised table: a box 2 m x 2 m (4 x 4 cells of 0.5 m) whose top is 0.75 m above the floor, with open edges a robot can drive off. The table is a box, not a plane, because plane collision is infinite.
     Conventions (see models/garcia.xml and src/maps/grid.h): world x East, y North, z up.
     Ground geoms (floors, table tops) have conaffinity 3 so the robots' wheels touch them;
     walls and obstacles have contype/conaffinity 1; grid lines are group-2 decoration.
     garcia_grid = rows cols square_m x0 y0 z0, (x0, y0) the north-west corner of cell (0, 0),
     z0 the height of the surface the cells lie on. -->
<mujoco model="tabletop">
  <custom>
    <numeric name="garcia_grid" data="4 4 0.5 -1.0 1.0 0.75"/>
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
    <geom name="floor" type="plane" pos="0.0000 0.0000 0" size="4.0000 4.0000 0.1" contype="1" conaffinity="3" material="arena_floor"/>
    <geom name="table" type="box" pos="0 0 0.375" size="1.0 1.0 0.375" contype="1" conaffinity="3" material="arena_table"/>
    <geom name="row_line_0" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 1.0000 0.7505" size="1.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_1" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 0.5000 0.7505" size="1.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_2" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 0.0000 0.7505" size="1.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_3" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 -0.5000 0.7505" size="1.0050 0.005 0.0005" material="arena_line"/>
    <geom name="row_line_4" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 -1.0000 0.7505" size="1.0050 0.005 0.0005" material="arena_line"/>
    <geom name="col_line_0" type="box" group="2" contype="0" conaffinity="0" pos="-1.0000 0.0000 0.7505" size="0.005 1.0050 0.0005" material="arena_line"/>
    <geom name="col_line_1" type="box" group="2" contype="0" conaffinity="0" pos="-0.5000 0.0000 0.7505" size="0.005 1.0050 0.0005" material="arena_line"/>
    <geom name="col_line_2" type="box" group="2" contype="0" conaffinity="0" pos="0.0000 0.0000 0.7505" size="0.005 1.0050 0.0005" material="arena_line"/>
    <geom name="col_line_3" type="box" group="2" contype="0" conaffinity="0" pos="0.5000 0.0000 0.7505" size="0.005 1.0050 0.0005" material="arena_line"/>
    <geom name="col_line_4" type="box" group="2" contype="0" conaffinity="0" pos="1.0000 0.0000 0.7505" size="0.005 1.0050 0.0005" material="arena_line"/>
  </worldbody>
</mujoco>
