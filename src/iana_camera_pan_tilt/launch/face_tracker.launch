<!-- Face tracker: points the head at the largest face in iana/faces_detected. -->
<launch>
  <node pkg="iana_camera_pan_tilt" type="face_tracker_node" name="face_tracker" output="screen">
    <rosparam command="load" file="$(find iana_camera_pan_tilt)/config/face_tracker.yaml"/>
  </node>
</launch>
