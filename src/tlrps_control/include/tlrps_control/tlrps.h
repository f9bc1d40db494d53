// TLRPS as a whole, without ROS (paper, section 3.1): the world model fed by the vision system's
// workspace descriptions, the executor, and the update protocol with CSR.
//
// The update protocol: at start the arm goes home first (out of the camera's view), and the first
// update waits until the world model has interpreted initial_frames frames taken with the arm home (a
// picture arrives late: far faster than real time, seconds of plant time late, and the arm's poses of
// occlusion_before before it hide what is under them; a picture taken before that is not counted); it is
// a full update (the workcell, every object as an Add, a Fail for each broken compartment). After it,
// each tick sends the changes gathered since the last update (the world model's, the compartments'
// health, the executor's own put-downs), or nothing when there are none. requestFull() (a new
// subscriber: a restarted CSR) makes the next update full again.
//
// tlrps_node converts ROS and LCM messages to and from these types, publishes, and keeps the time.
#pragma once

#include "tlrps_control/executor.h"
#include "tlrps_control/world_model.h"

#include <workcell_lcm/workspace.h>

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <tuple>
#include <map>
#include <string>
#include <vector>

namespace tlrps_control
{
/** @brief Parameters of TLRPS's core, with their defaults. */
struct TlrpsParams
{
  int initial_frames = 4;     // frames taken with the arm home, interpreted before the first (full) update
  double occlusion_before = 2.0;  // s before a picture's stamp from which the arm's poses hid things in
                                  // it (the camera draws the arm as tf had it, which lags)
  double occlusion_after = 0.3;   // s after it
  double full_update_period = 60.0;  // s between full updates after the first (0: only on request): a
                                     // subscriber that missed or was fed a wrong change resynchronises
  bool home_at_start = true;  // move the arm home before the first full update (false: replaying a
                              // bag, where no arm answers)
  ExecutorParams executor;
  WorldModelParams world_model;
};

/** @brief The world model's parameters for these types and this workcell: each type's symmetry and
 *  radius, and the association gate at most half the compartment pitch (a detection in the next
 *  compartment is not the object). */
WorldModelParams worldModelParams(WorldModelParams p, const workcell_description::ComponentTypes& types,
                                  const workcell_description::Workcell& workcell);

/** @brief Where TLRPS's core says what it does: info and error lines (the node logs them). */
struct TlrpsLog
{
  std::function<void(const std::string&)> info = [](const std::string&) {};
  std::function<void(const std::string&)> error = [](const std::string&) {};
};

/** @brief One update to CSR (workcell_msgs/WorldUpdate). */
struct UpdateOut
{
  bool full = false;
  std::uint32_t seq = 0;
  std::int64_t stamp_utime = 0;  // the frame it describes; 0 before any frame (the node stamps it now)
  std::vector<Change> changes;
};

class Tlrps
{
public:
  /** @brief Throws std::runtime_error (or std::invalid_argument) for bad parameters. */
  Tlrps(const ArmModel& arm, const workcell_description::ComponentTypes& types,
        const workcell_description::Workcell& workcell, const TlrpsParams& params, const TlrpsLog& log = TlrpsLog());
  Tlrps(const Tlrps&) = delete;
  Tlrps& operator=(const Tlrps&) = delete;

  /** @brief Interpret one frame of the vision system. Detections with a non-finite pose or of an
   *  unknown type are left out, each with an error line. A frame taken before the arm last took or
   *  let go of something is left out whole (see staleFrames()). */
  void frame(const workcell_lcm::Workspace& ws);
  /** @brief The compartments' health flags (the workcell's telemetry). False, with the reason, when
   *  the lists differ in length; unknown compartments are left out with an error line. stamp: when
   *  they were read (s; < 0 unknown): pictures taken before it do not count toward a Fail. */
  bool health(const std::vector<std::string>& compartments, const std::vector<bool>& operating, std::string* why,
              double stamp = -1.0);
  /** @brief The arm's joint state by name, measured at `stamp` (s of ROS time; < 0: unknown). False,
   *  with the reason, when it is malformed (nothing kept). A picture is interpreted with the poses the
   *  arm had from a little before it was taken until now hiding the table, not only the latest pose. */
  bool joints(const std::vector<std::string>& names, const std::vector<double>& positions, std::string* why,
              double stamp = -1.0);
  /** @brief The arm's status (moving, force switch, stop and the link that made the contact, command
   *  counts). */
  void status(bool moving, bool force_switch, const std::string& stopped_by, std::uint32_t trajectories,
              std::uint32_t gripper_commands, const std::string& stopped_link = "");

  /** @brief A task-level command. arm_connected: the arm subscribes to what TLRPS sends. True when it
   *  ended at once (report filled), false when under way. wall: the wall-clock time (s; < 0 unknown),
   *  for the timeouts of messages to the arm, which are lost or late in wall time. */
  bool command(const TaskCommand& cmd, bool arm_connected, double now, TaskReport* report, double wall = -1.0);
  /** @brief The REJECTED (WRONG) report of a command refused before it reached the executor (a node
   *  speaking as CSR that is not it), naming what the hand holds; nothing changes. */
  TaskReport refuse(const TaskCommand& cmd, const std::string& detail) const;
  /** @brief Who may command: "csr" or "user" (Executor::setMode). A change makes the next update full,
   *  so that the source taking control over resynchronises. */
  bool setControl(const std::string& mode, std::string* detail);
  const std::string& control() const
  {
    return exec_.mode();
  }
  /** @brief The next update is full (a new subscriber resynchronises). */
  void requestFull();

  /** @brief One tick of the loop at time now (s): homing at start, the executor, the update to send.
   *  Appends the commands for the arm to `out`; fills `update` when one is due (returns it in
   *  update->seq > 0). True when a command ended: `report` is filled. wall: as for command(). */
  bool tick(double now, bool arm_connected, std::vector<ArmCommand>* out, TaskReport* report, UpdateOut* update,
            double wall = -1.0);

  /** @brief What a restarted TLRPS needs to carry on under the same names (the node writes it to its
   *  state file at every change): the objects and their id counters, what the hand holds, the command
   *  under way and the update count, at time now, under `key` (what run it belongs to). */
  std::string state(double now, const std::string& key) const;
  /** @brief What state() depends on besides the clock (the world model's revision, the update count,
   *  the command under way, what the hand holds): equal values, the same state. */
  using StateRevision = std::tuple<unsigned long, std::uint32_t, long long, std::string>;
  StateRevision stateRevision() const;
  /** @brief Carry on from a previous TLRPS's state() (written no more than max_age before now, under
   *  the same key): its ids stay, the hand is taken over if the arm's force switch still says it holds
   *  something, and its command under way gets its one report (REJECTED, NOT_READY: send it again) at
   *  the first tick the arm answers. False, with why, if it is not this run's or malformed (nothing kept). */
  bool restore(const std::string& text, double now, double max_age, const std::string& key, std::string* why);

  /** @brief Frames interpreted so far. */
  unsigned long frames() const
  {
    return frames_;
  }
  /** @brief Frames left out because they were taken before the arm last took or let go of something,
   *  or came while a restarted TLRPS did not yet know whether the hand holds its command's object. */
  unsigned long staleFrames() const
  {
    return stale_;
  }
  bool homed() const
  {
    return homed_;
  }
  const WorldModel& model() const
  {
    return model_;
  }
  Executor& executor()
  {
    return exec_;
  }
  const ArmModel& arm() const
  {
    return arm_;
  }
  const workcell_description::ComponentTypes& types() const
  {
    return types_;
  }

private:
  ArmFeedback feedback(bool arm_connected, double wall) const;

  ArmModel arm_;
  workcell_description::ComponentTypes types_;
  workcell_description::Workcell workcell_;
  TlrpsParams params_;
  TlrpsLog log_;
  WorldModel model_;
  Executor exec_;

  ArmFeedback feedback_;
  /** @brief What the arm hid from the camera from `stamp` on: its pose then, and the object it held. */
  struct Seen
  {
    double stamp = 0.0;
    ArmState state;
    std::string held;
    std::vector<Occluder> discs;
  };
  std::deque<Seen> seen_;  // one entry each time the arm moved on by 0.03 rad or took or let go of something
  bool have_joints_ = false, have_status_ = false;
  std::vector<Change> pending_;  // changes since the last update
  std::int64_t snapshot_utime_ = 0;
  unsigned long frames_ = 0;
  unsigned long stale_ = 0;
  double hand_changed_at_ = -1.0;  // stamp of the joint state at which the hand last took or let go
  std::uint32_t seq_ = 0;
  bool sent_full_ = false;
  double last_full_ = 0.0;  // when the last full update went out
  bool resync_ = false;
  bool homing_started_ = false, homed_ = false;
  std::optional<Executor::Hand> restored_hand_;  // a previous TLRPS's hand, until the arm confirms it
  std::optional<TaskCommand> interrupted_;       // a previous TLRPS's command under way, to be reported
  double homed_at_ = -1.0;          // when the arm was home at start
  unsigned long frames_at_home_ = 0;  // frames interpreted that were taken with the arm home
};

}  // namespace tlrps_control
