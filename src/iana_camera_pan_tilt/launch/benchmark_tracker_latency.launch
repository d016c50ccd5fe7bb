<!-- Face tracker latency benchmark: the tracker with a fixed head (static TF from the script), faces from the script. -->
<launch>
  <include file="$(find iana_camera_pan_tilt)/launch/face_tracker.launch"/>
  <node pkg="iana_camera_pan_tilt" type="benchmark_tracker_latency.py" name="benchmark_tracker_latency"
        output="screen" required="true"/>
</launch>
