# IMVS office floor in the spirit of the thesis' institute (FHNW Brugg-Windisch, building 5, floor 2):
# 30 m x 15 m (450 m2), an east-west corridor (y 6.0-8.5) with five rooms on the south side behind a
# continuous window front (glass: the lidar sees through it) and six rooms on the north side.
# Doors are 1.0 m wide; each has a door sign on the corridor side. A stairwell (cliff) ends the corridor
# in the east. Three people walk between corridor and rooms.
name: imvs_office
start: [2.0, 7.25, 0.0]
wall_height: 2.8
walls:
  # outer walls west, north, east
  - points: [[0.3, 0.0], [0.0, 0.0], [0.0, 15.0], [30.0, 15.0], [30.0, 0.0], [29.7, 0.0]]
  # window front: glass panes between facade pillars at the room partitions
  - {points: [[0.30, 0.0], [5.85, 0.0]], material: glass}
  - {points: [[6.15, 0.0], [11.85, 0.0]], material: glass}
  - {points: [[12.15, 0.0], [17.85, 0.0]], material: glass}
  - {points: [[18.15, 0.0], [23.85, 0.0]], material: glass}
  - {points: [[24.15, 0.0], [29.70, 0.0]], material: glass}
  - points: [[5.85, 0.0], [6.15, 0.0]]   # facade pillar
  - points: [[11.85, 0.0], [12.15, 0.0]]   # facade pillar
  - points: [[17.85, 0.0], [18.15, 0.0]]   # facade pillar
  - points: [[23.85, 0.0], [24.15, 0.0]]   # facade pillar
  # corridor wall south (y = 6.0), 1.0 m doors 0.8 m from each room's west wall
  - points: [[0.00, 6.00], [0.80, 6.00]]
  - points: [[1.80, 6.00], [6.80, 6.00]]
  - points: [[7.80, 6.00], [12.80, 6.00]]
  - points: [[13.80, 6.00], [18.80, 6.00]]
  - points: [[19.80, 6.00], [24.80, 6.00]]
  - points: [[25.80, 6.00], [30.0, 6.00]]
  # corridor wall north (y = 8.5), 1.0 m doors 0.8 m from each room's west wall
  - points: [[0.00, 8.50], [0.80, 8.50]]
  - points: [[1.80, 8.50], [5.80, 8.50]]
  - points: [[6.80, 8.50], [10.80, 8.50]]
  - points: [[11.80, 8.50], [15.80, 8.50]]
  - points: [[16.80, 8.50], [20.80, 8.50]]
  - points: [[21.80, 8.50], [25.80, 8.50]]
  - points: [[26.80, 8.50], [30.0, 8.50]]
  # partitions between rooms
  - points: [[6.0, 0.0], [6.0, 6.0]]
  - points: [[12.0, 0.0], [12.0, 6.0]]
  - points: [[18.0, 0.0], [18.0, 6.0]]
  - points: [[24.0, 0.0], [24.0, 6.0]]
  - points: [[5.0, 8.5], [5.0, 15.0]]
  - points: [[10.0, 8.5], [10.0, 15.0]]
  - points: [[15.0, 8.5], [15.0, 15.0]]
  - points: [[20.0, 8.5], [20.0, 15.0]]
  - points: [[25.0, 8.5], [25.0, 15.0]]
obstacles:
  # desks (1.6 m x 0.8 m, 0.75 m high) at the windows of the south rooms and at the north walls, cabinets
  # (1.2 m high) beside them; heights matter for the cameras (and for the lidar below 0.39 m)
  - {box: [3.50, 1.00, 1.60, 0.80], height: 0.75}
  - {box: [5.55, 4.80, 0.50, 1.20], height: 1.20}
  - {box: [9.50, 1.00, 1.60, 0.80], height: 0.75}
  - {box: [11.55, 4.80, 0.50, 1.20], height: 1.20}
  - {box: [15.50, 1.00, 1.60, 0.80], height: 0.75}
  - {box: [17.55, 4.80, 0.50, 1.20], height: 1.20}
  - {box: [21.50, 1.00, 1.60, 0.80], height: 0.75}
  - {box: [23.55, 4.80, 0.50, 1.20], height: 1.20}
  - {box: [27.50, 1.00, 1.60, 0.80], height: 0.75}
  - {box: [29.55, 4.80, 0.50, 1.20], height: 1.20}
  - {box: [3.00, 14.20, 1.60, 0.80], height: 0.75}
  - {box: [8.00, 14.20, 1.60, 0.80], height: 0.75}
  - {box: [13.00, 14.20, 1.60, 0.80], height: 0.75}
  - {box: [18.00, 14.20, 1.60, 0.80], height: 0.75}
  - {box: [23.00, 14.20, 1.60, 0.80], height: 0.75}
  - {box: [28.00, 14.20, 1.60, 0.80], height: 0.75}
  - {box: [13.0, 8.15, 0.8, 0.6], height: 1.0}     # printer in the corridor
  - {circle: [7.2, 11.5, 0.3], height: 1.2}        # plant in room 5.2H11
cliffs:
  - points: [[28.7, 6.05], [29.95, 6.05], [29.95, 8.45], [28.7, 8.45]]   # stairwell going down
door_signs:
  - {room: "5.2A", x: 2.15, y: 6.00, yaw: 1.5708, height: 1.40,
     lines: ["Hochschule für Technik FHNW", "Institut für Mobile und Verteilte Systeme", "Sekretariat"]}
  - {room: "5.2B", x: 8.15, y: 6.00, yaw: 1.5708, height: 1.40,
     lines: ["Hochschule für Technik FHNW", "Institut für Mobile und Verteilte Systeme", "Prof. Dr. Jürg Lüthi"]}
  - {room: "5.2C", x: 14.15, y: 6.00, yaw: 1.5708, height: 1.40,
     lines: ["Hochschule für Technik FHNW", "Institut für 4D-Technologien", "Studiengang Informatik"]}
  - {room: "5.2D", x: 20.15, y: 6.00, yaw: 1.5708, height: 1.40,
     lines: ["Hochschule für Technik FHNW", "Institut für 4D-Technologien", "Dr. Käthi Bösch"]}
  - {room: "5.2E", x: 26.15, y: 6.00, yaw: 1.5708, height: 1.40,
     lines: ["Hochschule für Technik FHNW", "Institut für Mobile und Verteilte Systeme", "Labor Robotik"]}
  - {room: "5.2H10", x: 2.15, y: 8.50, yaw: -1.5708, height: 1.40,
     lines: ["Hochschule für Technik FHNW", "Institut für Mobile und Verteilte Systeme", "Besprechungsraum"]}
  - {room: "5.2H11", x: 7.15, y: 8.50, yaw: -1.5708, height: 1.40,
     lines: ["Hochschule für Technik FHNW", "Institut für Mobile und Verteilte Systeme", "Assistierende"]}
  - {room: "5.2H12", x: 12.15, y: 8.50, yaw: -1.5708, height: 1.40,
     lines: ["Hochschule für Technik FHNW", "Institut für 4D-Technologien", "Prof. Dr. Anna Müller"]}
  - {room: "5.2H13", x: 17.15, y: 8.50, yaw: -1.5708, height: 1.40,
     lines: ["Hochschule für Technik FHNW", "Institut für 4D-Technologien", "Daniel Weiß"]}
  - {room: "5.2H14", x: 22.15, y: 8.50, yaw: -1.5708, height: 1.40,
     lines: ["Hochschule für Technik FHNW", "Studiengang Informatik", "Projektraum"]}
  - {room: "5.2H15", x: 27.15, y: 8.50, yaw: -1.5708, height: 1.40,
     lines: ["Hochschule für Technik FHNW", "Hausdienst", "Küche"]}
people:
  # faces: folders relative to the faces_root parameter (shared/datasets/faces)
  - name: Abdullah Gul
    faces: lfw/images/Abdullah_Gul
    speed: 0.9
    path:
      - {x: 5.0, y: 7.6, pause: 6.0, yaw: 3.1416}    # stands facing west, towards the robot's start
      - {x: 26.0, y: 7.6, pause: 4.0, yaw: 3.1416}
  - name: Amelie Mauresmo
    faces: lfw/images/Amelie_Mauresmo
    speed: 0.7
    path:
      - {x: 16.0, y: 7.0, pause: 5.0, yaw: 3.1416}
      - [13.3, 7.0]
      - [13.3, 5.0]
      - {x: 15.0, y: 3.0, pause: 10.0, yaw: 1.5708}  # at her desk, facing the door
      - [13.3, 5.0]
      - [13.3, 7.0]
  - name: Kofi Annan
    faces: lfw/images/Kofi_Annan
    speed: 0.8
    path:
      - {x: 11.3, y: 6.9, pause: 5.0, yaw: 3.1416}
      - [11.3, 9.5]
      - {x: 12.5, y: 12.0, pause: 8.0, yaw: -1.5708}  # in room 5.2H12, facing the door
      - [11.3, 9.5]
