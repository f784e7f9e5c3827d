# Coverage with each sensor type on the continuous floor (docs/sensors.md, "Coverage by
# sensor type"): the Khepera arenas, the environments of datasets/environments and the
# floor plans of datasets/floorplans (read into 0.3 m cells, as docs/results.md's grid
# runs read them, starting where the grid starts) at a Khepera's scale, 55 mm a cell.
# Run by scripts/sensor-coverage.sh.
matrix:
  - kind: floor
    sensor: [laser, sonar, ir, grid]
    arena:
      - ../datasets/arenas/khepera_box_cylinder.env
      - ../datasets/arenas/khepera_two_rooms.env
      - ../datasets/arenas/khepera_l_shape.env
      - ../datasets/arenas/khepera_pillars.env
      - ../datasets/arenas/khepera_diagonal.env
      - ../datasets/arenas/khepera_post.env
  - kind: floor
    sensor: [laser, sonar, ir, grid]
    cell_mm: [55]
    arena:
      - ../datasets/environments/empty_room.env
      - ../datasets/environments/circles.env
      - ../datasets/environments/comb.env
      - ../datasets/environments/corridor_3.env
      - ../datasets/environments/diagonal_line.env
      - ../datasets/environments/maze.env
      - ../datasets/environments/ring.env
      - ../datasets/environments/rooms_doors.env
      - ../datasets/environments/split_merge.env
  - kind: floor
    sensor: [laser, sonar, ir, grid]
    cell_mm: [55]
    cell_size: [0.3]
    max_steps: [200000]
    arena:
      - ../datasets/floorplans/Freiburg52_scan.png
      - ../datasets/floorplans/lab_c_scan.png
      - ../datasets/floorplans/lab_ipa.png
      - ../datasets/floorplans/office_a_furnitures.png
