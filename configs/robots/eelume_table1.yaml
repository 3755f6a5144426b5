# Eelume-type articulated intervention AUV of the paper, link properties of its Table 1.
# Source: I.-L. G. Borlaug, K. Y. Pettersen, J. T. Gravdahl, "Combined kinematic and dynamic
# control of vehicle-manipulator systems", Section 5.1, Tables 1-3. Frames, joint axes and the
# thruster layout follow docs/model.md ("The paper's robots").
# Format: docs/robot-format.md.
# Total length 3.37 m, mass 85.6 kg, neutrally buoyant.
name: eelume_table1

fluid:
  density_kg_m3: 1000.0
  gravity_m_s2: 9.81
  current_m_s: [0.0, 0.0, 0.0]   # the paper simulates no current

# Paper Table 2 (the same for every link).
hydrodynamics:
  added_mass_coefficient: 1.0   # C_a, cross-section added mass
  added_mass_ratio_surge: 0.2   # alpha, surge added mass / cross-flow added mass
  drag_surge: 0.2               # C_d, nonlinear surge drag
  drag_roll: 0.1                # C_d_delta, nonlinear roll drag
  drag_crossflow: 0.5           # C_d_beta, nonlinear cross-flow drag
  drag_linear_crossflow: 0.1    # C_d_gamma, linear cross-sectional drag
  linear_drag_surge: 0.1        # beta, linear surge drag parameter
  linear_drag_roll: 0.1         # gamma, linear roll drag parameter

# Trapezoid rule on 10 stations; physical lever arm (docs/model.md, "Drag", Decision). Use
# lever_arm: normalised to mimic the original MATLAB code.
crossflow:
  points: 10
  lever_arm: physical

# The paper's zeta is the body twist of link 1, the back end.
base_link: link1

# Table 1: lengths and masses; every link a solid cylinder of radius 0.09 m. CG and CB
# default to mid-link and the displaced volume to mass / density (neutral buoyancy).
# Joint j connects link j to link j+1 at the end of link j (the default origin);
# joints 1, 3, 5, 7 rotate about z (yaw), joints 2, 4, 6, 8 about y (pitch).
links:
  - name: link1
    length_m: 0.62
    radius_m: 0.09
    mass_kg: 15.8
  - name: link2
    parent: link1
    length_m: 0.10
    radius_m: 0.09
    mass_kg: 2.5
    joint: {name: joint1, axis: [0, 0, 1]}
  - name: link3
    parent: link2
    length_m: 0.59
    radius_m: 0.09
    mass_kg: 15.0
    joint: {name: joint2, axis: [0, 1, 0]}
  - name: link4
    parent: link3
    length_m: 0.10
    radius_m: 0.09
    mass_kg: 2.5
    joint: {name: joint3, axis: [0, 0, 1]}
  - name: link5
    parent: link4
    length_m: 0.80
    radius_m: 0.09
    mass_kg: 20.4
    joint: {name: joint4, axis: [0, 1, 0]}
  - name: link6
    parent: link5
    length_m: 0.10
    radius_m: 0.09
    mass_kg: 2.5
    joint: {name: joint5, axis: [0, 0, 1]}
  - name: link7
    parent: link6
    length_m: 0.59
    radius_m: 0.09
    mass_kg: 15.0
    joint: {name: joint6, axis: [0, 1, 0]}
  - name: link8
    parent: link7
    length_m: 0.10
    radius_m: 0.09
    mass_kg: 2.5
    joint: {name: joint7, axis: [0, 0, 1]}
  - name: link9
    parent: link8
    length_m: 0.37
    radius_m: 0.09
    mass_kg: 9.4
    joint: {name: joint8, axis: [0, 1, 0]}

# Seven thrusters, +-100 N each (paper Table 1 "Thrusters" column; positions from
# docs/model.md, "The paper's robots").
thrusters:
  - name: thruster1
    link: link3
    position_m: [0.24, 0.0, 0.0]
    direction: [0, 0, 1]
    max_thrust_n: 100
  - name: thruster2
    link: link3
    position_m: [0.35, 0.0, 0.0]
    direction: [0, 1, 0]
    max_thrust_n: 100
  - name: thruster3
    link: link5
    position_m: [0.24, 0.0, 0.0]
    direction: [0, 0, 1]
    max_thrust_n: 100
  - name: thruster4
    link: link5
    position_m: [0.53, 0.15, 0.0]
    direction: [1, 0, 0]
    max_thrust_n: 100
  - name: thruster5
    link: link5
    position_m: [0.53, -0.15, 0.0]
    direction: [1, 0, 0]
    max_thrust_n: 100
  - name: thruster6
    link: link7
    position_m: [0.24, 0.0, 0.0]
    direction: [0, 1, 0]
    max_thrust_n: 100
  - name: thruster7
    link: link7
    position_m: [0.35, 0.0, 0.0]
    direction: [0, 0, 1]
    max_thrust_n: 100
