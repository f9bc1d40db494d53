// arm_sim's lockstep (no ROS): once the arm comes to rest the plant goes at real time until the
// controller's next command, for at most `limit` wall seconds (README, Lockstep). Wall and plant times
// in seconds; the node feeds it once per step and paces the plant at factor().
#pragma once

#include <algorithm>
#include <cstdint>

namespace workcell_sim
{
class Lockstep
{
public:
  /** @brief limit: wall seconds, at most, of real-time pace after the arm comes to rest (<= 0: never). */
  explicit Lockstep(double limit) : limit_(limit)
  {
  }

  /** @brief One step at wall time `wall`, plant time `t`: the arm was moving before it and is `moving`
   *  after. True when the pace changed (the caller starts its reckoning of due times afresh). */
  bool step(double wall, double t, bool was_moving, bool moving)
  {
    if (was_moving && !moving && limit_ > 0.0)
    {
      until_ = wall + limit_;
      answered_now_ = false;
    }
    const bool on = wall < until_;
    if (on == active_)
      return false;
    if (on)
    {
      ++waits_;
      from_plant_ = t;
      from_wall_ = wall;
    }
    else
    {
      plant_ += t - from_plant_;
      wall_ += wall - from_wall_;
      answered_ += answered_now_ ? 1 : 0;
    }
    active_ = on;
    return true;
  }

  /** @brief The controller's next trajectory or gripper command arrived: full pace again. */
  void commanded()
  {
    if (until_ > 0.0)
      answered_now_ = true;
    until_ = 0.0;
  }

  /** @brief The controller says it commands nothing more until its next task (arm/idle): what is left
   *  of the real-time pace is cut to `idle_limit` wall seconds from `wall`, long enough for the task
   *  to come at once (its sender's milliseconds are still the plant's), short enough that a task that
   *  does not come costs idle_limit, not the whole limit. */
  void idle(double wall, double idle_limit)
  {
    if (until_ > wall + idle_limit)
    {
      until_ = wall + std::max(0.0, idle_limit);
      ++idles_;
    }
  }

  /** @brief The pace for a plant asked to run at real_time_factor (0 or less: unpaced): real time while
   *  active, but a plant asked to run slower than real time is never made faster. */
  double factor(double real_time_factor) const
  {
    return active_ && !(real_time_factor > 0.0 && real_time_factor < 1.0) ? 1.0 : real_time_factor;
  }

  bool active() const
  {
    return active_;
  }
  /** @brief Whether, at wall time `wall`, the real-time pace still waits for the controller (no
   *  command since the rest, the limit not reached): a node may wait for its command until then. */
  bool awaiting(double wall) const
  {
    return wall < until_;
  }
  std::uint64_t waits() const
  {
    return waits_;
  }
  std::uint64_t answered() const
  {
    return answered_;
  }
  /** @brief Rests whose real-time pace arm/idle cut short. */
  std::uint64_t idles() const
  {
    return idles_;
  }
  double plantSeconds() const
  {
    return plant_;
  }
  double wallSeconds() const
  {
    return wall_;
  }

private:
  double limit_;
  double until_ = 0.0;
  bool active_ = false;
  bool answered_now_ = false;
  double from_plant_ = 0.0, from_wall_ = 0.0;
  std::uint64_t waits_ = 0, answered_ = 0, idles_ = 0;
  double plant_ = 0.0, wall_ = 0.0;
};
}  // namespace workcell_sim
