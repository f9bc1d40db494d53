// TLRPS's executor (no ROS): carries out one task-level command at a time on the arm.
//
// A command is checked first (REJECTED: unknown object or compartment, occupied compartment, bad or
// off-table coordinates, nothing held, busy, not in control) and then planned as far as it can be
// before any motion: the grasp and the release hand poses (UNREACHABLE_OBJECT, UNREACHABLE_LOCATION,
// or COLLISION when an object is in the way of all of them). Execution is a sequence of steps
// (approach above, open, descend, close, lift, transit, descend, release, retreat). Each motion is
// planned from where the arm is, cut into short pieces and sent piece by piece; the simulation runs
// one step ahead of the arm: the next piece, and what is left of the current one, are checked again
// against the latest world model before the next piece is sent. A piece that would collide, or an arm
// that stopped at contact, starts the recovery: back out of the contact, return a held object to where
// it was picked up, go to the home pose by a checked path, then report COLLISION naming the held
// object and the object in the path. A grasp whose force switch does not close is FAILED_GRASP.
//
// The executor is a state machine (Phase): IDLE without a command; NEXT_STEP between the steps of its
// queue; MOVING while a motion is sent piece by piece; GRIPPING while the fingers move. Each step kind
// has a handler that starts it; a failure starts the recovery, whose outcome is reported once the
// recovery's own steps are done.
//
// The executor never talks to the arm itself: tick() takes what the arm last said (ArmFeedback) and
// returns the commands to send (ArmCommand), so the same code runs under the node, in the gtests
// against the plant, and in benchmarks.
#pragma once

#include <map>
#include "tlrps_control/pick_place.h"
#include "tlrps_control/planner.h"
#include "tlrps_control/geometry.h"
#include "tlrps_control/task.h"
#include "tlrps_control/world_model.h"

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace tlrps_control
{
/** @brief Parameters of the executor, with their defaults. */
struct ExecutorParams
{
  PickPlaceParams pick_place;
  PlannerParams planner;
  // the safe pose: the tool point (x y z, table frame), hand down, beside the base where the arm hides
  // neither the bin nor the staging and scrap areas from the camera
  std::vector<double> home{ 0.02, 0.125, 0.10 };
  double home_opening_deg = 0.0;
  double piece_duration = 0.25;   // s of motion per piece of a path (the unit the simulation one step ahead checks)
  double lookahead = 1.0;         // s of motion ahead checked again against a changed world model
  double goal_tolerance = 0.003;  // rad: a piece has ended when every axis is this close to its end
  double timeout_margin = 10.0;   // s beyond a piece's (or the gripper's) expected duration
  // wall-clock s after which a trajectory the arm has not acknowledged (and has not begun to follow)
  // goes again: a message lost as a connection comes up is lost in wall time, not in plant time (far
  // faster than real time a second of plant time is milliseconds, less than a busy machine's delay)
  double resend_after = 1.0;
  double gripper_speed = 0.02;    // m/s of each finger, for the gripper's timeout
  double check_resolution = 0.01; // rad between the states checked along a piece
  double check_step = 0.0;        // m (0: off): and no point of the arm moving more than this between
                                  // two (half of it is as deep as the arm can go into something between
                                  // them; the arm's controller stops at 0.2 mm): 0.0004 takes every clip
                                  // of a wall the joint resolution misses, but under load (three runs on
                                  // two cores, 140 x) made the commands 15 to 35 % longer: off by default
  double safety_margin = 0.001;   // m: TLRPS keeps the arm this far from everything it has not to touch
                                  // (the world model is a few tenths of a millimetre off the world)
  std::string mode = "csr";       // who is in control at start: csr | user
  bool home_after = true;         // go home after commands: the camera sees the whole table again
  // with home_after, s of plant time without a command after a report before the arm goes home: back
  // to back commands go straight from one to the next (busy, 140 x, seeds 1 and 2: a put-at 9.7 s with
  // the trip home, 6.3 without), and whenever the arm waits it waits at home. A command that comes
  // while it is on its way there starts once it is. 0 (the default): home within each command, before
  // its report (with 1 s, truth_vision at 480 x, the default scenario, seed 1 had FAILED_GRASPs at a
  // staging place that 0 does not have; not understood yet, so not the default)
  double home_idle = 0.0;
  // a line and the motion after it go as one trajectory: up from a grasp, across and down to the
  // release; up from a release and home (no stop, no round trip of messages between them)
  bool blend = true;
  // after a COLLISION: "return" puts a held object back where it came from (or down nearby); "hold"
  // keeps it in the hand, as the paper's TLRPS does, for a put-down (or a put-in, put-at of it) to follow
  std::string recovery = "return";
  // the arm stopped at contact with something the world model does not have where it is (a part under
  // another, which the camera above cannot see): that spot, unseen_radius (m) round the grasp point, up
  // to where the arm stopped, is an obstacle for unseen_life s of plant time (0: never one), so that
  // the arm does not run into it again and again (a bumper's mark, as a navigation costmap keeps one)
  double unseen_radius = 0.025;
  double unseen_life = 600.0;
  // the arm stopped at contact but the check finds nothing there (it lets a touch shallower than its
  // penetration tolerance pass; the world model's shapes and places are a little off): the object the
  // world model has within contact_reach (m) of the stopped arm is what it touched, not an unseen one
  double contact_reach = 0.003;
  // the fingers, going down to grasp, stopped at contact with no object of the world model there, their
  // tips within target_reach (m) of the height of the top of the object to grasp, over it: they came
  // down on that object itself (its outline or place is a little off in the world model). No unseen
  // obstacle is marked on it (that blocked every grasp of it for unseen_life s), the report is a
  // FAILED_GRASP, and that opening direction is not used for it again while the world model has it
  // where it was, nor after unseen_life s. (A part standing on it that the palm meets leaves the
  // tips its height less the fingers' 36.5 mm above the object's top: 3.5 mm for the 40 mm types.)
  // 0: off
  double target_reach = 0.002;
  // after a stop at contact the hand rises at least rise_after_contact (m) before it moves sideways:
  // how tall the thing it met is nobody knows, and the fingers reach 36 mm below where the hand may
  // have met its top (3 cm left a finger tip 3 mm below a box's top; the move home ran into it)
  double rise_after_contact = 0.05;
  // where the overhead camera looks from (x y z, table frame; empty: straight down): the arm hides the
  // table along the camera's rays, a link high above casting its shadow centimetres out
  std::vector<double> camera;
};

/** @brief What the arm last said: /joint_states and the status of arm_sim (or a real controller). */
struct ArmFeedback
{
  bool valid = false;  // a joint state and a status have been received
  ArmState state;
  bool moving = false;          // a trajectory or the fingers are moving
  bool force_switch = false;    // the fingers closed on an object
  std::string stopped_by;       // the last trajectory stopped at contact (what the controller says it hit)
  std::string stopped_link;     // and the link (or held object) that made the contact, if it says ("": not)
  std::uint32_t trajectories = 0;     // trajectories the arm has received so far
  std::uint32_t gripper_commands = 0; // gripper commands the arm has received so far
  double wall = -1.0;  // wall-clock s when this feedback is used (< 0: unknown, the plant's clock stands in)
};

/** @brief One thing to send to the arm. */
struct ArmCommand
{
  enum Kind
  {
    TRAJECTORY,  // follow points (the first is where the arm is, at time 0)
    GRIPPER,     // opening (m, full width); <= 0 closes until the force switch closes
    STOP,        // an empty trajectory: stop where it is
  };
  Kind kind = STOP;
  std::vector<TrajectoryPoint> points;
  double opening = 0.0;
};

class Executor
{
public:
  /** @brief Throws std::runtime_error if the home pose is out of reach or in collision. */
  Executor(const ArmModel& arm, const workcell_description::ComponentTypes& types,
           const workcell_description::Workcell& workcell, WorldModel& model,
           const ExecutorParams& params = ExecutorParams());

  /** @brief Who may command: "csr" or "user". False (with the reason) for anything else, or while busy. */
  bool setMode(const std::string& mode, std::string* detail);
  const std::string& mode() const
  {
    return mode_;
  }
  /** @brief What the executor is doing. */
  enum class Phase
  {
    IDLE,       // no command under way: submit() or goHome() starts one
    NEXT_STEP,  // between steps: the next step of the queue starts (the report, when the queue is empty)
    MOVING,     // a motion is under way, piece by piece, each piece checked again one step ahead
    GRIPPING,   // the fingers are opening or closing
  };
  Phase phase() const
  {
    return phase_;
  }
  bool busy() const
  {
    return phase_ != Phase::IDLE;
  }

  /** @brief Move to the home pose by a checked path (as a robot homes at start), with no command and
   *  no report; busy() until it is there. False if busy. */
  bool goHome(const ArmFeedback& fb, double now);

  /** @brief Take a command. True when it ended at once (the report is filled: REJECTED, an UNREACHABLE_*
   *  or COLLISION found before any motion, or DONE with nothing to do); false when it is under way. */
  bool submit(const TaskCommand& cmd, const ArmFeedback& fb, double now, TaskReport* report);

  /** @brief Advance the command under way with the arm's latest feedback at time now (s). Appends the
   *  commands for the arm to `out` and the world model's own changes (an object put down) to
   *  `changes`. True when the command ended: `report` is filled. */
  bool tick(const ArmFeedback& fb, double now, std::vector<ArmCommand>* out, TaskReport* report,
            std::vector<Change>* changes);

  /** @brief The object in the hand, "" if none. */
  const std::string& held() const
  {
    return held_;
  }
  /** @brief What the hand holds, as a restarted TLRPS takes it over. */
  struct Hand
  {
    std::string held;  // "" for nothing
    Eigen::Isometry3d in_hand = Eigen::Isometry3d::Identity();
    double width = 0.0;
  };
  Hand hand() const
  {
    return Hand{ held_, in_hand_, held_width_ };
  }
  /** @brief Take over what the hand of a previous TLRPS held (the arm's force switch says it still
   *  does). False, with why, when busy or the object is unknown. */
  bool adoptHand(const Hand& h, std::string* why);
  /** @brief Take over an object the fingers closed on before the previous TLRPS recorded the grasp (it
   *  stopped between the plant's grasp and the gripper's acknowledgement): the hand, in state s, holds
   *  id where the world model has it. False, with why, when busy, id is unknown or held, or it is not
   *  between the fingers (its centre farther from the tool point than its footprint across, or than
   *  its height up or down). */
  bool adoptGrasp(const std::string& id, const ArmState& s, std::string* why);
  /** @brief The command under way, nullptr if none (homing is none). */
  const TaskCommand* inFlight() const
  {
    if (busy() && homing_)
      return queued_ ? &*queued_ : nullptr;
    return busy() ? &cmd_ : nullptr;
  }

  /** @brief The motion under way (planned waypoints), for display. */
  const std::vector<ArmState>& path() const
  {
    return path_;
  }
  const ArmState& home() const
  {
    return home_;
  }
  /** @brief The places the arm hides from an overhead camera in state s (the world model's occluders). */
  std::vector<Occluder> occluders(const ArmState& s) const;

  /** @brief Whether the arm in state s hides from the camera the object cmd takes or the place it puts it. */
  bool hidesTarget(const TaskCommand& cmd, const ArmState& s) const;
  CollisionWorld& world()
  {
    return world_;
  }
  /** @brief The last command carried out (reported): its plant seconds from acceptance to report, and
   *  a lower bound for the motions chosen (each segment no shorter than its largest joint move over
   *  that joint's velocity limit; each gripper motion the fingers' travel over their speed). */
  struct Cycle
  {
    std::uint32_t command_id = 0;
    double seconds = 0.0;
    double bound = 0.0;
  };
  const Cycle& lastCycle() const
  {
    return cycle_;
  }

  /** @brief Pieces re-checked against a changed world model so far (the one-step-ahead simulation). */
  long rechecks() const
  {
    return rechecks_;
  }

private:
  struct Step
  {
    enum Kind
    {
      PLAN,      // a planned motion to `target`
      LINE,      // along `line` (checked as it is, not planned)
      BACK_OUT,  // straight back to `target`, the last state known free (leaving a contact)
      OPEN,      // fingers to `width`
      CLOSE,     // close until the force switch closes
      GRASPED,   // the object is in the hand (if the force switch says so)
      RELEASED,  // the held object was put down
      PLACE,     // choose the release again with what the hand really holds, then carry it there
      RETURN,    // recovery: put the held object back where it was picked up, else on the table nearby
      ESCAPE,    // straight up to the approach height, out of a contact the arm started in
    };
    Kind kind;
    ArmState target;
    std::vector<ArmState> line;
    double width = 0.0;
    bool after_escape = false;  // PLAN: the arm already rose out of a contact it started in
    bool rise_clear = false;    // ESCAPE: after a stop at contact: rise as out of a contact (3 cm at least)
  };

  TaskReport reject(const TaskCommand& cmd, const std::string& detail,
                    TaskReport::Rejection why = TaskReport::WRONG) const;
  TaskReport result(TaskReport::Outcome outcome, const std::string& detail) const;
  bool validate(const TaskCommand& cmd, TaskReport* report) const;
  void queuePick();
  void queuePlace();
  void startRecovery(const TaskReport& report, bool back_out);
  /** @brief Start the step at the front of the queue: MOVING or GRIPPING when it is under way,
   *  NEXT_STEP when it is over at once (or failed and started the recovery). */
  Phase startStep(const ArmFeedback& fb, double now, std::vector<ArmCommand>* out, std::vector<Change>* changes);
  // one handler per step kind: each returns the phase the step leaves the executor in
  Phase startPlan(const Step& step, const ArmState& from, const ArmFeedback& fb, double now,
                  std::vector<ArmCommand>* out);
  Phase startLine(const Step& step, const ArmState& from, const ArmFeedback& fb, double now,
                  std::vector<ArmCommand>* out);
  Phase startGripper(const Step& step, const ArmFeedback& fb, double now, std::vector<ArmCommand>* out);
  Phase onGrasped(const ArmFeedback& fb);
  Phase onReleased(std::vector<Change>* changes);
  Phase startPlace(const ArmFeedback& fb, std::vector<ArmCommand>* out);
  Phase startReturn(const ArmFeedback& fb);
  Phase startEscape(const Step& step, const ArmState& from, const ArmFeedback& fb, double now,
                    std::vector<ArmCommand>* out);
  /** @brief MOVING: follow the piece under way (re-check, next piece, resend, timeout). */
  void tickMotion(const ArmFeedback& fb, double now, std::vector<ArmCommand>* out);
  /** @brief GRIPPING: wait for the gripper, or time out. */
  void tickGripper(const ArmFeedback& fb, double now, std::vector<ArmCommand>* out);
  /** @brief The queue is empty: the report (DONE, or the recovery's outcome). True if it is for a command. */
  bool finish(const ArmFeedback& fb, TaskReport* report);
  bool recovering() const
  {
    return outcome_.has_value();
  }
  bool startMotion(const ArmFeedback& fb, const std::vector<ArmState>& waypoints, const std::vector<double>& times,
                   double now, std::vector<ArmCommand>* out);
  void sendPiece(const ArmFeedback& fb, double now, std::vector<ArmCommand>* out);
  /** @brief Append the trajectory from `from` along the rest of the path (the piece under way on);
   *  its duration. */
  double sendRest(const ArmState& from, std::vector<ArmCommand>* out) const;
  /** @brief Append to the line in wp the motion of the next step (a PLAN, or after a grasp the
   *  PLACE's up, across and down), planned now; the steps queue is changed to match. False: nothing
   *  appended (the next step goes on its own). */
  bool blendNext(std::vector<ArmState>* wp);
  /** @brief Seconds of motion from the piece the arm is in to the end of the path. */
  double remaining() const;
  /** @brief Moves piece_ on to the piece the arm is in (at: its joint state at plant time now). */
  void follow(const ArmState& at, double now);
  bool pieceFree(std::size_t k, const ArmState* from, Contact* c);
  std::string blockerOf(const Contact& c) const;
  /** @brief The collision world to the world model, if it changed (refined: also if only the means of
   *  detections moved poses, as before planning a command). */
  void syncWorld(bool refined = false);
  void fail(const ArmFeedback& fb, TaskReport::Outcome outcome, const std::string& blocker, const std::string& detail,
            std::vector<ArmCommand>* out, bool stop);
  std::vector<ArmState> withFinger(std::vector<ArmState> path, double finger) const;
  /** @brief Queue the release at `place_`, first: to above it and down (unless `there`: the motion
   *  under way ends there), let go, and the retreat up. */
  void queueRelease(bool there = false);
  /** @brief Table spots near (x y) where a held object could be put down, nearest first. */
  std::vector<std::pair<double, double>> spotsNear(double x, double y) const;

  ArmModel arm_;
  workcell_description::ComponentTypes types_;
  workcell_description::Workcell workcell_;
  WorldModel& model_;
  ExecutorParams params_;
  Kinematics ik_;
  CollisionWorld world_;
  PickPlace pick_place_;
  Planner planner_;
  ArmState home_;
  std::string mode_;

  Phase phase_ = Phase::IDLE;
  bool homing_ = false;        // the motion under way is the executor's own (goHome): no report
  bool home_due_ = false;      // home_idle: a command ended away from home, at idle_since_
  double idle_since_ = 0.0;
  std::optional<TaskCommand> queued_;  // came while homing: starts once the arm is home
  TaskCommand cmd_;
  std::string type_;
  std::string compartment_;    // PUT_IN: the target
  double place_x_ = 0.0, place_y_ = 0.0;
  HandPose pick_, place_;
  std::deque<Step> steps_;
  std::optional<TaskReport> outcome_;  // set while recovering: what to report once the recovery is over
  int return_tries_ = 0;       // fresh choices of where to put a held object down, in this recovery
  std::string release_note_;   // where the recovery is putting the held object, said once it is released

  // the motion under way, piece by piece
  std::vector<ArmState> path_;
  std::vector<std::vector<ArmState>> pieces_;  // each: start, end
  std::vector<double> durations_;
  std::size_t piece_ = 0;
  double followed_at_ = 0.0;      // plant time of the last follow (or of the trajectory's sending)
  // the cycle time of the command under way
  double started_at_ = 0.0, last_now_ = 0.0, bound_ = 0.0, grip_from_ = 0.0;
  Cycle cycle_;
  std::size_t checked_to_ = 0;   // the pieces up to this one are free in the world model of checked_revision_
  ArmState piece_start_;
  std::uint32_t traj_base_ = 0;  // the arm's trajectory count that acknowledges the piece sent
  std::uint32_t grip_base_ = 0;  // the arm's gripper count that acknowledges the gripper command
  double deadline_ = 0.0;
  double piece_sent_at_ = 0.0;
  double sent_wall_ = -1.0;  // wall-clock s the trajectory or gripper command under way went (< 0: unknown)
  ArmState sent_from_;             // where the arm was when it went
  int resent_ = 0;              // times the piece under way was sent again, unacknowledged
  bool acked_ = false;          // the arm has acknowledged the piece (or gripper command) under way: its
                                // deadline then runs from when it was seen to start, not from when it went
                                // (far faster than real time, the message's transport is seconds of plant time)
  unsigned long synced_revision_ = ~0ul;
  unsigned long synced_refined_ = ~0ul;
  unsigned long checked_revision_ = ~0ul;
  std::string grasped_;        // object the fingers may touch in this motion (the one being grasped)
  long rechecks_ = 0;

  std::string held_;
  /** @brief Grasp directions whose fingers came down on an object, with where the world model had it. */
  struct Touched
  {
    double x = 0.0, y = 0.0, theta = 0.0;
    double since = 0.0;  // plant time of the first of them
    std::vector<double> directions;
  };
  std::map<std::string, Touched> touched_;
  /** @brief The directions not to grasp object id across at plant time now (see target_reach). */
  std::vector<double> avoidFor(const std::string& id, double now);
  /** @brief Whether the arm was going down, hand first, in the piece it was in (an unseen obstacle
   *  met then is under the fingers). */
  bool fingersLeading() const;
  /** @brief Whether the fingers, stopped at `at` going down to grasp, came down on the object itself. */
  bool cameDownOnTarget(const ArmState& at);
  Eigen::Isometry3d in_hand_ = Eigen::Isometry3d::Identity();
  double held_width_ = 0.0;
  double tallest_ = 0.0;  // the tallest component type (m): the highest tops the arm's shadow falls on
  double widest_ = 0.0;   // the widest footprint of a component type (m)
  double finger_ = -1.0;  // the fingers' position as last commanded; < 0: take the arm's word for it
};

}  // namespace tlrps_control
