# person_data node (loaded by launch/person_detection.launch).
database_path: ""                   # SQLite file; "" = $ROS_HOME/iana/persons.db (created on first start)
person_max_feature_vector_count: 30 # vectors kept per person; the oldest are deleted (thesis §4.9.1.1)
