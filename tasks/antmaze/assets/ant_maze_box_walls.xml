<!-- SERENE's ant maze (docs/spec.md §2.4) with the original's geometry: every
     wall a box, as in the original model. ant_maze.xml is the same maze with
     the border walls as planes, which is faster (docs/tasks/antmaze.md).
     MuJoCo's four-legged ant in a walled maze.
     Leg k's hip turns about z, its ankle lifts the foot; legs 1-4 point to
     (+x,+y), (-x,+y), (-x,-y), (+x,-y). -->
<mujoco model="serene_ant_maze">
  <!-- settotalmass rescales every body, the ballast included, so that the
       model weighs 25755: the ant then weighs 41.45 (torso 14.91), as in the
       original task. -->
  <compiler angle="degree" coordinate="local" inertiafromgeom="true" settotalmass="25755"/>
  <option timestep="0.005" integrator="RK4" gravity="0 0 -9.81"/>
  <!-- njmax and nconmax are MuJoCo's defaults, the original's limits. Its
       stack heuristic, 5 (njmax + nv)^2 numbers, reserves 10.6 MB per mjData;
       the ant's Newton solver needs about 900 + 7 numbers per constraint row
       (measured: 1236 at 50 rows), so 100000 covers all 500 rows many times. -->
  <size njmax="500" nconmax="100" nstack="100000"/>

  <default>
    <joint armature="1" damping="1" limited="true"/>
    <!-- Ant geoms collide with the floor and walls (conaffinity 1), never
         with each other (conaffinity 0). -->
    <geom contype="1" conaffinity="0" condim="3" density="5" friction="1 0.5 0.5" margin="0.01"
          rgba="0.8 0.6 0.4 1"/>
    <default class="leg">
      <geom type="capsule" size="0.08"/>
    </default>
    <default class="wall">
      <geom type="box" conaffinity="1" rgba="0.9 0.9 0.9 1"/>
    </default>
  </default>

  <worldbody>
    <light directional="true" pos="0 0 10" dir="0 0 -1"/>
    <geom name="floor" type="plane" pos="5 5 0" size="35 35 40" conaffinity="1" rgba="0.8 0.9 0.8 1"/>

    <body name="torso" pos="-25 -25 0.6">
      <joint name="root" type="free" armature="0" damping="0" limited="false" margin="0.01"/>
      <!-- An ellipsoid with three equal radii, as in the original: its
           inertia and floor collision follow the ellipsoid formulas. -->
      <geom name="torso" type="ellipsoid" size="0.25 0.25 0.25"/>
      <geom name="head" type="sphere" size="0.25" pos="0.4 0 0.25" density="0.01" rgba="1 0.5 0.3 1"/>

      <body name="leg_1">
        <geom name="leg_1" class="leg" fromto="0 0 0 0.2 0.2 0"/>
        <body name="thigh_1" pos="0.2 0.2 0">
          <joint name="hip_1" type="hinge" axis="0 0 1" range="-30 30"/>
          <geom name="thigh_1" class="leg" fromto="0 0 0 0.2 0.2 0"/>
          <body name="foot_1" pos="0.2 0.2 0">
            <joint name="ankle_1" type="hinge" axis="-1 1 0" range="30 70"/>
            <geom name="foot_1" class="leg" fromto="0 0 0 0.4 0.4 0"/>
          </body>
        </body>
      </body>

      <body name="leg_2">
        <geom name="leg_2" class="leg" fromto="0 0 0 -0.2 0.2 0"/>
        <body name="thigh_2" pos="-0.2 0.2 0">
          <joint name="hip_2" type="hinge" axis="0 0 1" range="-30 30"/>
          <geom name="thigh_2" class="leg" fromto="0 0 0 -0.2 0.2 0"/>
          <body name="foot_2" pos="-0.2 0.2 0">
            <joint name="ankle_2" type="hinge" axis="1 1 0" range="-70 -30"/>
            <geom name="foot_2" class="leg" fromto="0 0 0 -0.4 0.4 0"/>
          </body>
        </body>
      </body>

      <body name="leg_3">
        <geom name="leg_3" class="leg" fromto="0 0 0 -0.2 -0.2 0"/>
        <body name="thigh_3" pos="-0.2 -0.2 0">
          <joint name="hip_3" type="hinge" axis="0 0 1" range="-30 30"/>
          <geom name="thigh_3" class="leg" fromto="0 0 0 -0.2 -0.2 0"/>
          <body name="foot_3" pos="-0.2 -0.2 0">
            <joint name="ankle_3" type="hinge" axis="-1 1 0" range="-70 -30"/>
            <geom name="foot_3" class="leg" fromto="0 0 0 -0.4 -0.4 0"/>
          </body>
        </body>
      </body>

      <body name="leg_4">
        <geom name="leg_4" class="leg" fromto="0 0 0 0.2 -0.2 0"/>
        <body name="thigh_4" pos="0.2 -0.2 0">
          <joint name="hip_4" type="hinge" axis="0 0 1" range="-30 30"/>
          <geom name="thigh_4" class="leg" fromto="0 0 0 0.2 -0.2 0"/>
          <body name="foot_4" pos="0.2 -0.2 0">
            <joint name="ankle_4" type="hinge" axis="1 1 0" range="30 70"/>
            <geom name="foot_4" class="leg" fromto="0 0 0 0.4 -0.4 0"/>
          </body>
        </body>
      </body>
    </body>

    <!-- Walls, half-height 2: the border, then the maze's three inner walls. -->
    <geom name="wall_north" class="wall" pos="5 40 0" size="35 0.3 2"/>
    <geom name="wall_south" class="wall" pos="5 -30 0" size="35 0.3 2"/>
    <geom name="wall_east" class="wall" pos="40 5 0" size="0.3 35 2"/>
    <geom name="wall_west" class="wall" pos="-30 5 0" size="0.3 35 2"/>
    <geom name="wall_inner_west" class="wall" pos="-15 20 0" size="0.3 17 2"/>
    <geom name="wall_inner_south" class="wall" pos="-3 -15 0" size="13 0.3 2"/>
    <geom name="wall_inner_east" class="wall" pos="10 -15 0" size="0.3 15 2"/>

    <!-- A fixed ellipsoid far above the maze, never reached. The original
         model has it; settotalmass counts its mass, which is why the ant is
         so heavy. -->
    <body name="ballast">
      <geom name="ballast" type="ellipsoid" size="3 3 3" pos="0 0 100" conaffinity="1" rgba="0.9 0.2 0.2 1"/>
    </body>
  </worldbody>

  <!-- In the order of the controller's outputs. -->
  <actuator>
    <motor name="hip_4" joint="hip_4" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="ankle_4" joint="ankle_4" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="hip_1" joint="hip_1" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="ankle_1" joint="ankle_1" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="hip_2" joint="hip_2" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="ankle_2" joint="ankle_2" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="hip_3" joint="hip_3" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="ankle_3" joint="ankle_3" gear="150" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
