// The simulated plant: the ground truth of the tabletop world and the Alpha I moving in it.
//
// Kinematic, as the real stepper-driven arm is: joints follow trajectories within their velocity
// limits; if a link (or the held object) would pass into anything, the arm stops where it was and
// says what it hit. The gripper's only sensor is its force switch: it closes on an object only when
// the object's graspable extent lies between the fingers. A released object comes to rest on what is
// below it (Bullet sweep test) and is installed if it lands in a compartment that accepts its type.
// No ROS here; arm_sim is the node around it. TLRPS never includes this: it sees the plant only
// through the arm's topics, as it would a real arm.
#pragma once

#include <workcell_description/config.h>

#include <workcell_geometry/arm_model.h>
#include <workcell_geometry/scene.h>

#include <Eigen/Geometry>

#include <map>
#include <set>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace workcell_sim
{
using workcell_geometry::ArmModel;
using workcell_geometry::ArmState;
using workcell_geometry::Contact;
using workcell_geometry::LinkPoses;
using workcell_geometry::Scene;
using workcell_geometry::TrajectoryPoint;

/** @brief A refused request to the plant (unknown id, bad pose, bad trajectory). */
class PlantError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/** @brief Parameters of the plant, with their defaults. */
struct PlantParams
{
  double finger_speed = 0.02;        // m/s of each finger (half the opening speed)
  double penetration = 2e-4;         // m: contacts deeper than this are collisions, unless the motion
                                     // began touching that thing and does not move towards it
  double touching = 1e-3;            // m: as near as this at a motion's start is touching
  double pad_overlap = 0.005;        // m of an object's height that must lie between the finger pads
  double upright_tolerance = 0.95;   // cosine: the hand must point down to grasp from above
  // objects are not added or moved where the gripper works: within this of the grasp point (m, around
  // the object's outline) while the grasp point is below hand_clear_height
  double hand_clearance = 0.05;
  double hand_clear_height = 0.10;
  // a part put down (by a person: addObject, moveObject) partly on another stays on it only if its
  // centre is over the other's top (within the other's inscribed circle); else it slides off beside
  // it, outwards, by up to slide_reach (m), onto the first spot where it rests on the table
  double slide_reach = 0.10;
};

/** @brief One object of the ground truth. */
struct PlantObject
{
  std::string id;
  std::string type;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // centre, table frame
  double theta = 0.0;                                  // degrees
  bool held = false;
  bool failed = false;
  std::string compartment;  // installed in, empty if none
  double installed_at = 0.0;  // plant time of the installation
};

/** @brief The whole plant at one moment: what a restarted arm_sim carries on from (its state file).
 *  Motions under way are not part of it: a plant restored from it stands still. */
struct PlantSnapshot
{
  double time = 0.0;
  ArmState arm;
  bool closing = false;          // the gripper's last command was to close
  double finger_target = 0.0;    // where an opening gripper was going
  std::string held;              // what the hand holds, "" if nothing
  Eigen::Isometry3d held_in_hand = Eigen::Isometry3d::Identity();
  std::map<std::string, int> counters;  // the last id number given per type
  std::vector<PlantObject> objects;
};

/** @brief A snapshot as text (one line per item, every number to full precision). */
std::string toText(const PlantSnapshot& s);
/** @brief The snapshot a text of toText() describes; throws PlantError naming the first bad line. */
PlantSnapshot snapshotFromText(const std::string& text);

/** @brief What arm_sim keeps in its state file so that a respawned arm_sim carries on: the plant, the
 *  launch it belongs to, when it was written and the node's command counters. */
struct SavedState
{
  std::string key;              // the launch (run id and the files it loaded): another launch's is not carried on
  double saved_wall = 0.0;      // wall time of the writing, seconds
  unsigned long trajectories = 0;
  unsigned long gripper_commands = 0;
  PlantSnapshot plant;
};

/** @brief The state file's text (a header of four lines, then toText() of the plant). */
std::string savedStateToText(const SavedState& s);
/** @brief Parse a state file's text. Returns false when it is another launch's (its key is not `key`) or
 *  not a state file at all; throws PlantError naming the problem when it is this launch's but malformed. */
bool savedStateFromText(const std::string& text, const std::string& key, SavedState* out);
/** @brief The plant's clock for a plant carried on at wall time `now_wall` from `s`: it goes on from
 *  where it would be had the plant not stopped, at `real_time_factor` (0 or less: unpaced, or a clock
 *  that is not the plant's own: it stays where it was), never back. */
double carriedOnTime(const SavedState& s, double now_wall, double real_time_factor);

class Plant
{
public:
  Plant(const ArmModel& arm, const workcell_description::ComponentTypes& types,
        const workcell_description::Workcell& workcell, const PlantParams& params = PlantParams());
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  /** @brief Add an object at rest at (x y), theta degrees; returns its id (<type>-<k>). Throws PlantError. */
  std::string addObject(const std::string& type, double x, double y, double theta);
  /** @brief Take an object out of the world. Throws PlantError for an unknown or held id. */
  void removeObject(const std::string& id);
  /** @brief Put an object at rest at another table pose. Throws PlantError. */
  void moveObject(const std::string& id, double x, double y, double theta);
  /** @brief Break an object: it no longer operates. Throws PlantError for an unknown id. */
  void breakObject(const std::string& id);
  const std::map<std::string, PlantObject>& objects() const
  {
    return objects_;
  }

  /** @brief Follow a trajectory from the current state. Throws PlantError for a malformed one (nothing changes). */
  void followTrajectory(const std::vector<TrajectoryPoint>& points);
  /** @brief Stop where the arm is. */
  void stop();
  /** @brief Gripper command: opening <= 0 closes until the force switch closes or the fingers meet;
   *  a positive opening (m, full width) moves the fingers to it, releasing whatever they hold. */
  void setGripper(double opening);

  /** @brief Advance the plant by dt seconds. */
  void step(double dt);

  /** @brief The plant as it is now (see PlantSnapshot). */
  PlantSnapshot snapshot() const;
  /** @brief Replace the whole world by s: objects, arm, what the hand holds, the ids given, the clock.
   *  Throws PlantError, changing nothing, when s does not fit this plant (an unknown type, a held
   *  object that is not among its objects, an arm state outside the joint limits). */
  void restore(const PlantSnapshot& s);

  const ArmState& arm() const
  {
    return state_;
  }
  /** @brief Put the arm in a configuration directly (tests, initial pose); throws if it collides or is out of limits. */
  void setArm(const ArmState& s);
  bool moving() const
  {
    return !trajectory_.empty();
  }
  bool gripperClosed() const
  {
    return closing_ && finger_stopped_;
  }
  bool fingersMoving() const
  {
    return !finger_stopped_;
  }
  bool forceSwitch() const
  {
    return !held_.empty();
  }
  const std::string& held() const
  {
    return held_;
  }
  const Contact& stoppedBy() const
  {
    return stopped_by_;
  }
  double time() const
  {
    return time_;
  }
  /** @brief Each compartment (row-major) and whether it holds an operating, installed component. */
  std::vector<std::pair<std::string, bool>> health() const;
  /** @brief Pose of every arm link in the table frame. */
  LinkPoses linkPoses(const ArmState& s) const;
  /** @brief Whether the arm in state s (with the held object) touches anything; fills contact. */
  bool inCollision(const ArmState& s, Contact* contact = nullptr);

  const ArmModel& model() const
  {
    return arm_;
  }

private:
  void placeAtRest(PlantObject& o);
  /** @brief A part that came to rest on the edge of another slides off it (PlantParams::slide_reach). */
  void slideOffEdge(PlantObject& o);
  void keepClearOfHand(const std::string& type, double x, double y) const;
  void updateInstallation(PlantObject& o);
  void syncObject(const PlantObject& o);
  std::string graspCandidate(const LinkPoses& poses, double finger, double* width, double* centre) const;
  // whether next presses into something: a new contact beyond the tolerance, or a step towards what
  // the motion began touching; fills contact with it
  bool pressesIn(const ArmState& next, Contact* contact);
  // a trajectory or a gripper motion begins: what the arm touches, and where it is
  void beginMotion();
  PlantObject& get(const std::string& id);

  ArmModel arm_;
  workcell_description::ComponentTypes types_;
  workcell_description::Workcell workcell_;
  PlantParams params_;
  Scene scene_;
  std::map<std::string, PlantObject> objects_;
  std::map<std::string, int> counters_;
  ArmState state_;
  std::vector<TrajectoryPoint> trajectory_;
  double trajectory_time_ = 0.0;
  bool closing_ = false;
  double finger_target_ = 0.0;  // half opening the fingers move to when not closing
  bool finger_stopped_ = true;
  std::string held_;
  Eigen::Isometry3d held_in_hand_ = Eigen::Isometry3d::Identity();
  std::string grasping_;  // candidate object while the fingers close on it
  double grasp_centre_ = 0.0;
  double grasp_width_ = 0.0;   // its width across the fingers  // where its outline's middle is from its centre, across the fingers
  Contact stopped_by_;
  // what the arm touched where the current motion (trajectory or gripper) began: it may slide along
  // those or leave them, not move towards them (see pressesIn())
  workcell_geometry::Scene::Touches start_touches_;
  std::set<std::string> start_touched_;  // the things in start_touches_
  LinkPoses start_poses_;                // the links where the motion began
  Eigen::Vector3d start_held_ = Eigen::Vector3d::Zero();  // the held object's centre then
  double time_ = 0.0;
  // finger pad geometry in the hand frame, from the URDF
  double pad_x_min_ = 0.0;
  double pad_x_max_ = 0.0;
  double pad_half_z_ = 0.0;
};

}  // namespace workcell_sim
