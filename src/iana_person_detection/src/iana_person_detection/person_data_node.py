"""ROS wrapper of PersonStore: the get_all_persons, add_person and update_person_features services."""

import os
import sqlite3

import rospy
from iana_msgs.msg import FaceVector, Person
from iana_msgs.srv import (AddPerson, AddPersonResponse, GetAllPersons, GetAllPersonsResponse,
                           UpdatePersonFeatures, UpdatePersonFeaturesResponse)

from .person_store import (InvalidInputError, PersonStore, StoreError, UnknownPersonError,
                           default_database_path)


def person_to_msg(record) -> Person:
    """iana_msgs/Person from a PersonRecord or KnownPerson."""
    return Person(id=int(record.id), name=record.name,
                  face_vectors=[FaceVector(vector=[float(v) for v in row]) for row in record.vectors])


def vectors_from_msg(face_vectors):
    return [list(fv.vector) for fv in face_vectors]


class PersonDataNode:
    """Opens the store once; every service call is one SQLite transaction."""

    def __init__(self):
        path = os.path.expanduser(rospy.get_param("~database_path", "") or default_database_path())
        max_count = int(rospy.get_param("~person_max_feature_vector_count", 30))
        self.store = None
        self.error = None
        try:
            self.store = PersonStore(path, max_count, log_warning=rospy.logwarn)
            rospy.loginfo("person database %s (schema %d)", self.store.path, self.store.schema_version)
        except (StoreError, OSError, sqlite3.Error, ValueError) as error:
            # Keep serving: every call then answers with this error instead of the node dying.
            self.error = "person database %s unusable: %s" % (path, error)
            rospy.logerr(self.error)
        rospy.Service("get_all_persons", GetAllPersons, self.handle_get_all_persons)
        rospy.Service("add_person", AddPerson, self.handle_add_person)
        rospy.Service("update_person_features", UpdatePersonFeatures, self.handle_update_person_features)

    def handle_get_all_persons(self, _request):
        if self.store is None:
            raise rospy.ServiceException(self.error)
        try:
            return GetAllPersonsResponse(persons=[person_to_msg(p) for p in self.store.all_persons()])
        except sqlite3.Error as error:
            rospy.logerr("get_all_persons failed: %s", error)
            raise rospy.ServiceException("database error: %s" % error)

    def handle_add_person(self, request):
        if self.store is None:
            return AddPersonResponse(success=False, message=self.error)
        try:
            record = self.store.add_person(request.name, vectors_from_msg(request.face_vectors))
        except InvalidInputError as error:
            rospy.logwarn("add_person rejected: %s", error)
            return AddPersonResponse(success=False, message=str(error))
        except sqlite3.Error as error:
            rospy.logerr("add_person failed: %s", error)
            return AddPersonResponse(success=False, message="database error: %s" % error)
        rospy.loginfo("stored person %d '%s' with %d face vectors", record.id, record.name, len(record.vectors))
        return AddPersonResponse(success=True, message="", person=person_to_msg(record))

    def handle_update_person_features(self, request):
        if self.store is None:
            return UpdatePersonFeaturesResponse(success=False, message=self.error)
        try:
            record = self.store.update_person_features(request.person_id, vectors_from_msg(request.face_vectors))
        except UnknownPersonError:
            rospy.logwarn("update_person_features: unknown person id %d", request.person_id)
            return UpdatePersonFeaturesResponse(success=False, message="unknown person_id %d" % request.person_id)
        except InvalidInputError as error:
            rospy.logwarn("update_person_features rejected: %s", error)
            return UpdatePersonFeaturesResponse(success=False, message=str(error))
        except sqlite3.Error as error:
            rospy.logerr("update_person_features failed: %s", error)
            return UpdatePersonFeaturesResponse(success=False, message="database error: %s" % error)
        return UpdatePersonFeaturesResponse(success=True, message="", person=person_to_msg(record))


def main():
    rospy.init_node("person_data")
    node = PersonDataNode()
    rospy.spin()
    if node.store is not None:
        node.store.close()
