# table1_robot OUT.json: the default UR5 of ccvfh-grasp with a place pose, 10 cm above the table,
# for each class of the Washington RGB-D Scenes table_1 video. The camera's mount is unknown: place
# the base from each frame's support plane (ccvfh-dataset robot-for-plane).
table1_robot() {
  local out=$1
  ccvfh-grasp --print-robot ur5 --output "$out.tmp"
  sed -i 's/^  "place": {$/  "place": {"cap": {"position": [0.3, 0.45, 0.1]}, "coffee_mug": {"position": [0.1, 0.45, 0.1]}, "bowl": {"position": [-0.1, 0.45, 0.1]}, "soda_can": {"position": [0.3, -0.45, 0.1]}, "flashlight": {"position": [0.1, -0.45, 0.1]},/' "$out.tmp"
  mv "$out.tmp" "$out"
}
