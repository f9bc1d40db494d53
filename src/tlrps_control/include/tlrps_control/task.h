// The CSR -> TLRPS language of the paper (section 2.2) without ROS: a task-level command and the
// report that ends it. The node converts these to and from workcell_msgs/TaskCommand and TaskReport,
// whose constants they share.
#pragma once

#include <cstdint>
#include <string>

namespace tlrps_control
{
/** @brief One task-level command (workcell_msgs/TaskCommand). */
struct TaskCommand
{
  enum Verb
  {
    PUT_IN = 0,    // move object from where it is into the (empty) compartment
    PUT_AT = 1,    // place object on the tabletop at (x y)
    PUT_DOWN = 2,  // put the held object down on the tabletop at (x y)
  };
  std::uint32_t id = 0;
  std::string source;  // "csr" or "user"
  int verb = PUT_IN;
  std::string object;
  std::string compartment;
  double x = 0.0;
  double y = 0.0;
};

/** @brief How a command ended (workcell_msgs/TaskReport): done, or one of the paper's exceptions. */
struct TaskReport
{
  enum Outcome
  {
    DONE = 0,
    FAILED_GRASP = 1,
    COLLISION = 2,
    UNREACHABLE_OBJECT = 3,
    UNREACHABLE_LOCATION = 4,
    REJECTED = 5,
  };
  /** @brief REJECTED only: why (workcell_msgs/TaskReport's REJECTED_*): a passing cause or a wrong command. */
  enum Rejection
  {
    WRONG = 0,
    BUSY = 1,
    NOT_IN_CONTROL = 2,
    NOT_READY = 3,
  };
  std::uint32_t command_id = 0;
  std::string source;  // the command's source, as sent: a sender takes only the reports of its own commands
  Outcome outcome = DONE;
  std::string object;
  std::string object_in_path;
  double x = 0.0;
  double y = 0.0;
  std::string detail;
  Rejection rejection = WRONG;
  std::string held;  // what the hand holds once the command has ended ("" for nothing)
};

/** @brief "put-in", "put-at", "put-down" (or "verb <n>" for an unknown one). */
std::string verbName(int verb);
/** @brief "DONE", "FAILED_GRASP", ... */
std::string outcomeName(int outcome);

}  // namespace tlrps_control
