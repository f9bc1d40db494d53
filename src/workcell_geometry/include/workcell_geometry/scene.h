// The Bullet scene of the tabletop (no ROS): the table, the bin's walls, objects by their type's
// shape, and the Alpha I's links posed by its joints, with an attached (held) object. Contact and
// rest queries name what they hit. The plant keeps its ground truth in one; TLRPS keeps its belief
// (the world model) in another, to check motions before they are made.
#pragma once

#include <workcell_description/config.h>

#include "workcell_geometry/arm_model.h"

#include <Eigen/Geometry>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace workcell_geometry
{
/** @brief What stopped (or would stop) the arm: the link (or held object) and what it ran into. */
struct Contact
{
  std::string link;
  std::string object;  // an object id, "table" or "bin"
  bool empty() const
  {
    return object.empty();
  }
};

/** @brief The symmetry of every type, for WorldModelParams::symmetry. */
std::map<std::string, double> symmetries(const workcell_description::ComponentTypes& types);

class Scene
{
public:
  /** @brief penetration: contacts deeper than this (m) are collisions; touching is not. */
  /** inflate (m, 0: none): what clear() asks. */
  Scene(const ArmModel& arm, const workcell_description::ComponentTypes& types,
        const workcell_description::Workcell& workcell, double penetration, double inflate = 0.0);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /** @brief Add the object, or move it, to a pose (its centre), table frame. */
  void setObject(const std::string& id, const std::string& type, const Eigen::Isometry3d& pose);
  void removeObject(const std::string& id);
  /** @brief Something the arm ran into that no sensor names: a vertical cylinder standing on the table
   *  at (x y), radius and height in m, under id (replacing one of that id; removeObject takes it away).
   *  The arm's checks meet it; objects do not come to rest on it (restHeight). */
  void setObstacle(const std::string& id, double x, double y, double radius, double height);
  bool hasObject(const std::string& id) const;
  /** @brief The object's pose (its centre), table frame; false if there is no such object. */
  bool objectPose(const std::string& id, Eigen::Isometry3d* pose) const;

  /** @brief Height of the object's centre when dropped from `from` onto what is below it (not the arm). */
  double restHeight(const std::string& id, const Eigen::Isometry3d& from);

  /** @brief The object held by the hand at this pose in the hand's frame; "" holds nothing. */
  void attach(const std::string& id, const Eigen::Isometry3d& in_hand = Eigen::Isometry3d::Identity());
  const std::string& attached() const
  {
    return attached_;
  }
  const Eigen::Isometry3d& inHand() const
  {
    return in_hand_;
  }

  /** @brief Pose the arm (and what it holds) at s. */
  void pose(const ArmState& s);
  /** @brief The same, with the link poses already computed. */
  void pose(const ArmState& s, const LinkPoses& poses);
  /** @brief Pose the arm at s and report the first contact; the fingers may touch `grasped`. `only`
   *  (one flag per collision link, then one for the held object, as clear() fills it): check those alone. */
  bool check(const ArmState& s, Contact* contact = nullptr, const std::string& grasped = "",
             const std::vector<bool>* only = nullptr);
  /** @brief How near a link (or the held object) is to one thing, at its closest point. */
  struct Touch
  {
    double distance = 0.0;     // m; negative: they overlap (Bullet's depth, no exact figure)
    Eigen::Vector3d normal;    // from the thing towards the link, at the closest point
    Eigen::Vector3d origin;    // the link's (or the held object's) origin, table frame
  };
  /** @brief (link or held object, what it is near) to how near. */
  using Touches = std::map<std::pair<std::string, std::string>, Touch>;
  /** @brief True if the arm at s, and what it holds, are at least the constructor's `inflate` from
   *  everything but the object `grasped` (for the fingers) and one another: checked with each link and
   *  the held object that much larger on every side (Bullet reports two boxes only once they overlap,
   *  so no query of a distance would do). False when the scene inflates nothing. `near` (given):
   *  one flag per link and one for the held object, true for each part that is not that clear. */
  bool clear(const ArmState& s, const std::string& grasped = "", std::vector<bool>* near = nullptr);

  /** @brief Pose the arm at s and find everything within `within` m of a link or the held object,
   *  overlaps however shallow included (check() ignores those within the penetration tolerance). */
  Touches contacts(const ArmState& s, const std::string& grasped = "", double within = 1e-3);

  /** @brief The height (m) of the lowest point of the arm's links whose names contain `part` (the
   *  finger tips: "finger") with the arm at s; infinity if no link's name does. */
  double lowest(const ArmState& s, const std::string& part) const;

  /** @brief Every arm link's pose in the table frame. */
  LinkPoses linkPoses(const ArmState& s) const;
  const Eigen::Isometry3d& base() const
  {
    return base_;
  }
  const ArmModel& arm() const
  {
    return arm_;
  }
  /** @brief The tolerance of check() from now on (m, as the constructor's penetration). */
  void setPenetration(double penetration)
  {
    penetration_ = penetration;
  }
  double penetration() const
  {
    return penetration_;
  }

private:
  struct Bullet;
  // check() (all null: stop at the first contact deeper than the tolerance) and contacts() (all given:
  // every overlap, whatever its depth)
  bool probe(const ArmState& s, const std::string& grasped, Contact* contact, Touches* all, double within = 0.0,
             const std::vector<bool>* only = nullptr, std::vector<bool>* hits = nullptr);
  ArmModel arm_;
  workcell_description::ComponentTypes types_;
  double penetration_;
  double inflate_ = 0.0;
  bool inflating_ = false;  // probe() for clear(): the inflated shapes, any overlap a contact
  Eigen::Isometry3d base_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<Bullet> bullet_;
  std::string attached_;
  Eigen::Isometry3d in_hand_ = Eigen::Isometry3d::Identity();
  std::vector<bool> base_link_;  // per collision link: part of the base, which stands on the table
};

}  // namespace workcell_geometry
