hexarotor: {mass: 4.85, inertia: [0.122, 0.123, 0.235], arm_length: 0.4,
            thrust_coefficient: 5.6e-5, drag_coefficient: 1.1e-6,
            tilt_alpha_deg: 13.6, tilt_beta_deg: 0, omega_min: 0, omega_max: 659.7,
            motor_time_constant: 0.05, gravity: 9.81}
controller: {mode: cascade, c1: 2, c2: 3, lambda: 1, roll_pitch_k3: 6, roll_pitch_k4: 8,
             yaw_k3: 3, yaw_k4: 4, max_tilt_deg: 60}
simulation: {physics_rate: 1000, physics_steps_per_control: 4, start_from_hover: false, record_rate: 50}
