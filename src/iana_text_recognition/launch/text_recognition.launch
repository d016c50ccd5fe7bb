<launch>
  <!-- Door-sign reader: zoom_camera/image_raw -> texts_in_image (iana_msgs/TextsInImage). -->
  <arg name="image" default="zoom_camera/image_raw" doc="camera image topic to read"/>
  <arg name="config" default="$(find iana_text_recognition)/config/text_recognition.yaml"/>
  <node pkg="iana_text_recognition" type="text_recognition_node" name="text_recognition" output="screen">
    <rosparam command="load" file="$(arg config)" subst_value="true"/>
    <remap from="zoom_camera/image_raw" to="$(arg image)"/>
  </node>
</launch>
