<!-- The Acroname Garcia, as a template: the scene composer (src/physics/scene_builder.cc) copies
     the body "garcia" once per robot, prefixing every name with "rN/", and copies <default> and
     <asset> once. The <actuator> section defines the wheel servos: by default the World runs
     that servo itself with these gains (src/physics/wheel_motor.h) and the actuators are not
     copied; SceneSpec::wheels = kMujocoActuators copies them per robot. Units: metres, kilograms, seconds. Orientations are
     quaternions only, so the model does not depend on the arena's compiler angle setting.

     Frame: the body origin is the midpoint of the wheel axle at axle height; x forward, y left,
     z up. Sources: footprint 0.272 m x 0.193 m with the axle 0.107 m
     behind the nose (Acroname Garcia API sources, Emulab garcia-pilot, Player garcia driver);
     wheel diameter 0.1016 m (4 in) and track 0.1778 m (same sources); 3648 encoder ticks per
     wheel revolution (the thesis, Chapter III); six IR rangers at the poses of the Garcia API
     (Emulab/Player); two downward edge detectors under the front corners (Acroname).
     ESTIMATES (not published): all masses, inertias (MuJoCo computes them from the geom shapes
     and the masses below), heights, the caster size and position, motor torque limit and
     servo gain, contact parameters.

     Geom groups: 0 = body (collides, seen by rangers), 1 = visual only (seen by rangers),
     2 = floor decoration (never collides, not seen by rangers), 3 = collision-only (hidden,
     not seen by rangers). Collision bits: wheels and caster have contype 2 and conaffinity 0,
     so they touch only ground geoms (arena floors and table tops declare conaffinity 3); the
     chassis has contype/conaffinity 1 and touches walls, obstacles and other robots. -->
<mujoco model="garcia">
  <default>
    <default class="garcia">
      <geom group="0" contype="1" conaffinity="1" condim="3" friction="0.6 0.005 0.0001"/>
      <site group="4" size="0.006" rgba="1 0.2 0.2 1"/>
      <!-- armature: the gearmotor's reflected rotor inertia (estimate: ~1e-6 kg m^2 x gear ratio^2);
           it also keeps the velocity servo stable under explicit Euler integration. -->
      <joint damping="0" armature="0.002"/>
      <!-- Velocity servo standing in for the Garcia's motor + PID board (estimate): torque =
           kv * (ctrl - qvel), ctrl in rad/s (0.40 m/s max = 7.87 rad/s), limited to 0.35 N m;
           kv * timestep / inertia stays below 1 up to a 5 ms step. -->
      <velocity kv="0.4" ctrllimited="true" ctrlrange="-9 9" forcelimited="true" forcerange="-0.35 0.35"/>
      <default class="garcia_wheel">
        <!-- Collision wheel: a sphere of the wheel radius (analytic, smooth contact with planes
             and boxes). Stiff contact so that the rolling radius stays within ~0.1 mm of the
             nominal one (odometry uses the nominal 0.1016 m diameter). -->
        <geom type="sphere" size="0.0508" group="3" contype="2" conaffinity="0" condim="3"
              friction="1.0 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" rgba="0 0 0 0"/>
      </default>
      <default class="garcia_visual">
        <geom group="1" contype="0" conaffinity="0" mass="0"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="garcia_chassis" rgba="0.85 0.55 0.10 1"/>
    <material name="garcia_tyre" rgba="0.08 0.08 0.08 1"/>
    <material name="garcia_mark" rgba="0.95 0.95 0.95 1"/>
  </asset>

  <worldbody>
    <body name="garcia" childclass="garcia" pos="0 0 0.0508">
      <freejoint name="root"/>
      <!-- Chassis: the published footprint 0.272 x 0.193 m, axle 0.107 m behind the nose, so it
           spans x = -0.165 .. +0.107. Height 0.02 .. 0.11 m above the floor (estimate).
           Mass 1.25 kg (estimate; the whole robot is about 1.35 kg with batteries). -->
      <geom name="chassis" type="box" pos="-0.029 0 0.0142" size="0.136 0.0965 0.045"
            mass="1.25" material="garcia_chassis"/>
      <!-- Heading mark on the top plate, for top-down images (visual only). -->
      <geom name="mark" class="garcia_visual" type="box" pos="0.07 0 0.0597" size="0.03 0.02 0.0005"
            material="garcia_mark"/>
      <!-- Rear caster: frictionless (condim 1, priority over the floor), sphere of 0.02 m
           (estimate) at x = -0.14 under the tail. -->
      <geom name="caster" type="sphere" size="0.02" pos="-0.14 0 -0.0308" group="3" contype="2"
            conaffinity="0" condim="1" priority="1" mass="0.02" rgba="0 0 0 0"/>

      <!-- IR range finders (Sharp GP2D12 type, 4 to 18 in): poses in the axle frame from the
           Garcia API sources; the ray is the site's +x axis; height 0.07 m above the floor
           (estimate). Readings are measured from the site (the sensor face). -->
      <site name="ir_front_left" pos="0.105 0.045 0.0192" quat="0.9659258 0 0 0.2588190"/>
      <site name="ir_front_right" pos="0.105 -0.045 0.0192" quat="0.9659258 0 0 -0.2588190"/>
      <site name="ir_side_left" pos="0.080 0.020 0.0192" quat="0.7071068 0 0 0.7071068"/>
      <site name="ir_side_right" pos="0.080 -0.020 0.0192" quat="0.7071068 0 0 -0.7071068"/>
      <site name="ir_rear_left" pos="-0.050 0.070 0.0192" quat="0 0 0 1"/>
      <site name="ir_rear_right" pos="-0.050 -0.070 0.0192" quat="0 0 0 1"/>
      <!-- Edge (ledge) detectors: under the front corners (Acroname), 0.02 m above the floor
           (the chassis bottom); the site's +x axis points down. -->
      <site name="edge_left" pos="0.095 0.085 -0.0308" quat="0.7071068 0 0.7071068 0"/>
      <site name="edge_right" pos="0.095 -0.085 -0.0308" quat="0.7071068 0 0.7071068 0"/>

      <!-- Driven wheels: diameter 0.1016 m, track 0.1778 m (wheel centres at y = +-0.0889).
           Mass 0.05 kg each (estimate). Positive rotation about +y rolls the robot forward. -->
      <body name="left_wheel" pos="0 0.0889 0">
        <joint name="left_wheel" type="hinge" axis="0 1 0"/>
        <geom name="left_wheel" class="garcia_wheel" mass="0.05"/>
        <geom name="left_tyre" class="garcia_visual" type="cylinder" size="0.0508 0.01"
              quat="0.7071068 -0.7071068 0 0" material="garcia_tyre"/>
      </body>
      <body name="right_wheel" pos="0 -0.0889 0">
        <joint name="right_wheel" type="hinge" axis="0 1 0"/>
        <geom name="right_wheel" class="garcia_wheel" mass="0.05"/>
        <geom name="right_tyre" class="garcia_visual" type="cylinder" size="0.0508 0.01"
              quat="0.7071068 -0.7071068 0 0" material="garcia_tyre"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <velocity name="left_motor" class="garcia" joint="left_wheel"/>
    <velocity name="right_motor" class="garcia" joint="right_wheel"/>
  </actuator>
</mujoco>
