# kobuki_emulator parameters (private). The emulator is a test device, not part of the robot.
device_link: /tmp/iana_kobuki   # symlink to the pty slave, created on start and after each emulated reconnect
seed: 0                         # seed of the gyro noise
gyro_noise: 0.05                # deg, standard deviation of the reported heading
frame_id: odom                  # frame of the ground-truth pose (the emulated base starts at its origin)
external_physics: false         # true: hardware in the loop, the simulator moves the base (physics/* topics, remapped in hil.launch)
# Measurement errors of the emulated encoders and gyro: iana_sim's simulator.yaml odometry values, so a
# hardware-in-the-loop run drifts like a simulated one (exact encoders would give it better odometry than sim:=true).
wheel_slip_std: 0.01            # m per sqrt(m) of travel of each wheel, random slip
gyro_drift_per_revolution: 0.0349   # rad (2 deg) heading error per full turn (gyro scale error, thesis 3.2.2)
gyro_noise_density: 0.001       # rad/sqrt(s), white noise of the integrated heading
