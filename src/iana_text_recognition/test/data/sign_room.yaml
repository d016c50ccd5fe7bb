# A 2.8 m x 4 m room for the simulator rostest: the robot starts 1.7 m in front of one door sign and faces it.
name: sign_room
start: [1.0, 2.0, 0.0]
wall_height: 2.6
walls:
  - points: [[0.0, 0.0], [2.8, 0.0], [2.8, 4.0], [0.0, 4.0], [0.0, 0.0]]
door_signs:
  - {room: "5.2C", x: 2.80, y: 2.00, yaw: 3.1416, height: 1.40,
     lines: ["Hochschule für Technik FHNW", "Institut für 4D-Technologien", "Studiengang Informatik"]}
