<launch>
  <!-- IANA's voice: the iana/speech/say action server (espeak-ng). -->
  <arg name="mute" default="false" doc="true: write WAV files instead of playing sound"/>
  <arg name="wav_directory" default="" doc="where muted utterances go; empty = $ROS_HOME/iana_speech"/>
  <arg name="config" default="$(find iana_speech)/config/speech_node.yaml" doc="parameter file of speech_node"/>
  <node pkg="iana_speech" type="speech_node" name="speech_node" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="mute" value="$(arg mute)"/>
    <param name="wav_directory" value="$(arg wav_directory)"/>
  </node>
</launch>
