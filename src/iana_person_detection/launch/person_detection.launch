<!-- Person detection: the person store (services) and the detector/recogniser on the wide camera. -->
<launch>
  <arg name="database_path" default="" doc="SQLite person database; empty = $ROS_HOME/iana/persons.db"/>
  <arg name="detector" default="hog" doc="hog | haar"/>
  <node pkg="iana_person_detection" type="person_data" name="person_data" output="screen">
    <rosparam command="load" file="$(find iana_person_detection)/config/person_data.yaml"/>
    <param name="database_path" value="$(arg database_path)"/>
  </node>
  <node pkg="iana_person_detection" type="person_detection_node" name="person_detection" output="screen">
    <rosparam command="load" file="$(find iana_person_detection)/config/person_detection.yaml"/>
    <param name="detector" value="$(arg detector)"/>
  </node>
</launch>
