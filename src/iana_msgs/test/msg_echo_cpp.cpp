// Test helper: a C++ node that deserialises every iana_msgs type it receives on in/<Type> and
// republishes it on out/<Type>, and answers the three person services deterministically.
// The Python rostest (msg_roundtrip.py) checks that what comes back equals what it sent.
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <string>
#include <deque>
#include <vector>

#include "iana_msgs_includes.h"
#include <iana_msgs/AddPerson.h>
#include <iana_msgs/GetAllPersons.h>
#include <iana_msgs/UpdatePersonFeatures.h>


namespace {

template <typename M>
void AddEcho(ros::NodeHandle& nh, const std::string& name, std::deque<ros::Publisher>* pubs,
             std::deque<ros::Subscriber>* subs) {
  // A deque keeps the address of each publisher stable for the lambda below.
  pubs->push_back(nh.advertise<M>("out/" + name, 10, true));
  ros::Publisher* pub = &pubs->back();
  subs->push_back(nh.subscribe<M>("in/" + name, 10,
                                  [pub](const typename M::ConstPtr& m) { pub->publish(*m); }));
}


bool GetAllPersons(iana_msgs::GetAllPersons::Request&, iana_msgs::GetAllPersons::Response& res) {
  iana_msgs::Person p;
  p.id = 7;
  p.name = "Jürg Müller";
  iana_msgs::FaceVector v;
  for (size_t i = 0; i < v.vector.size(); ++i) v.vector[i] = 0.01f * static_cast<float>(i);
  p.face_vectors.push_back(v);
  res.persons.push_back(p);
  return true;
}

bool AddPerson(iana_msgs::AddPerson::Request& req, iana_msgs::AddPerson::Response& res) {
  res.success = true;
  res.person.id = 42;
  res.person.name = req.name;
  res.person.face_vectors = req.face_vectors;
  return true;
}

bool UpdatePersonFeatures(iana_msgs::UpdatePersonFeatures::Request& req,
                          iana_msgs::UpdatePersonFeatures::Response& res) {
  res.success = req.person_id == 42;
  res.message = res.success ? "" : "unknown person_id";
  res.person.id = req.person_id;
  res.person.face_vectors = req.face_vectors;
  return true;
}

}  // namespace


int main(int argc, char** argv) {
  ros::init(argc, argv, "msg_echo_cpp");
  ros::NodeHandle nh;
  std::deque<ros::Publisher> pubs;
  std::deque<ros::Subscriber> subs;
  std::string names;
#define IANA_MSG(T)                                       \
  AddEcho<iana_msgs::T>(nh, #T, &pubs, &subs); \
  names += std::string(#T) + "\n";
#include "iana_msgs_type_list.h"
#undef IANA_MSG

  ros::Publisher types_pub = nh.advertise<std_msgs::String>("echo_types", 1, true);
  std_msgs::String types;
  types.data = names;
  types_pub.publish(types);

  ros::ServiceServer get_all = nh.advertiseService("get_all_persons", &GetAllPersons);
  ros::ServiceServer add = nh.advertiseService("add_person", &AddPerson);
  ros::ServiceServer update = nh.advertiseService("update_person_features", &UpdatePersonFeatures);
  ros::spin();
  return 0;
}
