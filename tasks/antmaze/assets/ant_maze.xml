<!-- SERENE's ant maze (docs/spec.md §2.4): MuJoCo's four-legged ant in a walled maze.
     Leg k's hip turns about z, its ankle lifts the foot; legs 1-4 point to
     (+x,+y), (-x,+y), (-x,-y), (+x,-y). -->
<mujoco model="serene_ant_maze">
  <!-- settotalmass rescales every body, the ballast included, so that the
       model weighs 25755: the ant then weighs 41.45 (torso 14.91), as in the
       original task. -->
  <compiler angle="degree" coordinate="local" inertiafromgeom="true" settotalmass="25755"/>
  <!-- collision="predefined": only the <contact> pairs below are tested, so
       MuJoCo skips its broadphase (a principal-axes frame and a sort of
       the bodies, in each of RK4's four stages). -->
  <option timestep="0.005" integrator="RK4" gravity="0 0 -9.81" collision="predefined"/>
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
    <!-- What MuJoCo mixes from an ant geom and the floor or a wall. -->
    <pair condim="3" friction="1 1 0.5 0.5 0.5" margin="0.01"/>
    <default class="leg">
      <geom type="capsule" size="0.08"/>
    </default>
    <default class="wall">
      <geom type="box" conaffinity="1" rgba="0.9 0.9 0.9 1"/>
    </default>
    <!-- Its size only draws it: MuJoCo's planes are infinite. -->
    <default class="border">
      <geom type="plane" size="35 2 1" conaffinity="1" rgba="0.9 0.9 0.9 1"/>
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

    <!-- The border: the original's boxes (half-size 35 x 0.3 x 2, centred on
         x, y = -30 and 40) as planes at their inner faces, facing inwards.
         Inside the arena it is the same surface, but a plane costs MuJoCo a
         few dot products where a box 70 m long passes the bounding-sphere
         test of every ant geom and goes to the box-capsule and the general
         convex (ellipsoid) collision functions. Each quat has entries of 1/2,
         so the rotation taking z to the normal is exact. -->
    <geom name="wall_north" class="border" pos="5 39.7 0" quat="0.5 0.5 -0.5 0.5"/>
    <geom name="wall_south" class="border" pos="5 -29.7 0" quat="0.5 -0.5 0.5 0.5"/>
    <geom name="wall_east" class="border" pos="39.7 5 0" quat="0.5 -0.5 -0.5 0.5"/>
    <geom name="wall_west" class="border" pos="-29.7 5 0" quat="0.5 0.5 0.5 0.5"/>
    <!-- The maze's three inner walls, boxes of half-height 2. -->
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

  <!-- Every pair the broadphase could find: each ant geom with the floor and
       each wall, never with another ant geom or the ballast. MuJoCo's
       compiler sorts them by body pair, unstably; AntModel then puts them in
       the broadphase's order, as written here (the ant's bodies, then the
       world's geoms, then the body's geoms), so the contacts come in the
       same order: the same doubles (tasks/antmaze/contact_pairs.hpp). A geom
       added to the model needs its pairs here. -->
  <contact>
    <pair geom1="floor" geom2="torso"/>
    <pair geom1="floor" geom2="head"/>
    <pair geom1="wall_north" geom2="torso"/>
    <pair geom1="wall_north" geom2="head"/>
    <pair geom1="wall_south" geom2="torso"/>
    <pair geom1="wall_south" geom2="head"/>
    <pair geom1="wall_east" geom2="torso"/>
    <pair geom1="wall_east" geom2="head"/>
    <pair geom1="wall_west" geom2="torso"/>
    <pair geom1="wall_west" geom2="head"/>
    <pair geom1="wall_inner_west" geom2="torso"/>
    <pair geom1="wall_inner_west" geom2="head"/>
    <pair geom1="wall_inner_south" geom2="torso"/>
    <pair geom1="wall_inner_south" geom2="head"/>
    <pair geom1="wall_inner_east" geom2="torso"/>
    <pair geom1="wall_inner_east" geom2="head"/>
    <pair geom1="floor" geom2="leg_1"/>
    <pair geom1="wall_north" geom2="leg_1"/>
    <pair geom1="wall_south" geom2="leg_1"/>
    <pair geom1="wall_east" geom2="leg_1"/>
    <pair geom1="wall_west" geom2="leg_1"/>
    <pair geom1="wall_inner_west" geom2="leg_1"/>
    <pair geom1="wall_inner_south" geom2="leg_1"/>
    <pair geom1="wall_inner_east" geom2="leg_1"/>
    <pair geom1="floor" geom2="thigh_1"/>
    <pair geom1="wall_north" geom2="thigh_1"/>
    <pair geom1="wall_south" geom2="thigh_1"/>
    <pair geom1="wall_east" geom2="thigh_1"/>
    <pair geom1="wall_west" geom2="thigh_1"/>
    <pair geom1="wall_inner_west" geom2="thigh_1"/>
    <pair geom1="wall_inner_south" geom2="thigh_1"/>
    <pair geom1="wall_inner_east" geom2="thigh_1"/>
    <pair geom1="floor" geom2="foot_1"/>
    <pair geom1="wall_north" geom2="foot_1"/>
    <pair geom1="wall_south" geom2="foot_1"/>
    <pair geom1="wall_east" geom2="foot_1"/>
    <pair geom1="wall_west" geom2="foot_1"/>
    <pair geom1="wall_inner_west" geom2="foot_1"/>
    <pair geom1="wall_inner_south" geom2="foot_1"/>
    <pair geom1="wall_inner_east" geom2="foot_1"/>
    <pair geom1="floor" geom2="leg_2"/>
    <pair geom1="wall_north" geom2="leg_2"/>
    <pair geom1="wall_south" geom2="leg_2"/>
    <pair geom1="wall_east" geom2="leg_2"/>
    <pair geom1="wall_west" geom2="leg_2"/>
    <pair geom1="wall_inner_west" geom2="leg_2"/>
    <pair geom1="wall_inner_south" geom2="leg_2"/>
    <pair geom1="wall_inner_east" geom2="leg_2"/>
    <pair geom1="floor" geom2="thigh_2"/>
    <pair geom1="wall_north" geom2="thigh_2"/>
    <pair geom1="wall_south" geom2="thigh_2"/>
    <pair geom1="wall_east" geom2="thigh_2"/>
    <pair geom1="wall_west" geom2="thigh_2"/>
    <pair geom1="wall_inner_west" geom2="thigh_2"/>
    <pair geom1="wall_inner_south" geom2="thigh_2"/>
    <pair geom1="wall_inner_east" geom2="thigh_2"/>
    <pair geom1="floor" geom2="foot_2"/>
    <pair geom1="wall_north" geom2="foot_2"/>
    <pair geom1="wall_south" geom2="foot_2"/>
    <pair geom1="wall_east" geom2="foot_2"/>
    <pair geom1="wall_west" geom2="foot_2"/>
    <pair geom1="wall_inner_west" geom2="foot_2"/>
    <pair geom1="wall_inner_south" geom2="foot_2"/>
    <pair geom1="wall_inner_east" geom2="foot_2"/>
    <pair geom1="floor" geom2="leg_3"/>
    <pair geom1="wall_north" geom2="leg_3"/>
    <pair geom1="wall_south" geom2="leg_3"/>
    <pair geom1="wall_east" geom2="leg_3"/>
    <pair geom1="wall_west" geom2="leg_3"/>
    <pair geom1="wall_inner_west" geom2="leg_3"/>
    <pair geom1="wall_inner_south" geom2="leg_3"/>
    <pair geom1="wall_inner_east" geom2="leg_3"/>
    <pair geom1="floor" geom2="thigh_3"/>
    <pair geom1="wall_north" geom2="thigh_3"/>
    <pair geom1="wall_south" geom2="thigh_3"/>
    <pair geom1="wall_east" geom2="thigh_3"/>
    <pair geom1="wall_west" geom2="thigh_3"/>
    <pair geom1="wall_inner_west" geom2="thigh_3"/>
    <pair geom1="wall_inner_south" geom2="thigh_3"/>
    <pair geom1="wall_inner_east" geom2="thigh_3"/>
    <pair geom1="floor" geom2="foot_3"/>
    <pair geom1="wall_north" geom2="foot_3"/>
    <pair geom1="wall_south" geom2="foot_3"/>
    <pair geom1="wall_east" geom2="foot_3"/>
    <pair geom1="wall_west" geom2="foot_3"/>
    <pair geom1="wall_inner_west" geom2="foot_3"/>
    <pair geom1="wall_inner_south" geom2="foot_3"/>
    <pair geom1="wall_inner_east" geom2="foot_3"/>
    <pair geom1="floor" geom2="leg_4"/>
    <pair geom1="wall_north" geom2="leg_4"/>
    <pair geom1="wall_south" geom2="leg_4"/>
    <pair geom1="wall_east" geom2="leg_4"/>
    <pair geom1="wall_west" geom2="leg_4"/>
    <pair geom1="wall_inner_west" geom2="leg_4"/>
    <pair geom1="wall_inner_south" geom2="leg_4"/>
    <pair geom1="wall_inner_east" geom2="leg_4"/>
    <pair geom1="floor" geom2="thigh_4"/>
    <pair geom1="wall_north" geom2="thigh_4"/>
    <pair geom1="wall_south" geom2="thigh_4"/>
    <pair geom1="wall_east" geom2="thigh_4"/>
    <pair geom1="wall_west" geom2="thigh_4"/>
    <pair geom1="wall_inner_west" geom2="thigh_4"/>
    <pair geom1="wall_inner_south" geom2="thigh_4"/>
    <pair geom1="wall_inner_east" geom2="thigh_4"/>
    <pair geom1="floor" geom2="foot_4"/>
    <pair geom1="wall_north" geom2="foot_4"/>
    <pair geom1="wall_south" geom2="foot_4"/>
    <pair geom1="wall_east" geom2="foot_4"/>
    <pair geom1="wall_west" geom2="foot_4"/>
    <pair geom1="wall_inner_west" geom2="foot_4"/>
    <pair geom1="wall_inner_south" geom2="foot_4"/>
    <pair geom1="wall_inner_east" geom2="foot_4"/>
  </contact>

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
