#pragma once
// Hardware interface: a two-finger parallel gripper (Weiss WSG 50).

namespace kg {

class Gripper {
 public:
  virtual ~Gripper() = default;
  // Moves the fingers towards an opening `width` (metres, between the
  // fingertip faces) with a grip force limit (newtons).
  virtual void Move(double width, double force_limit) = 0;
  // Current opening between the fingertip faces, metres.
  virtual double width() const = 0;
  // True when the fingers have stopped on an object at the force limit
  // (width above the closed width).
  virtual bool holding() const = 0;
  // The grip force the fingers apply now, newtons (magnitude).
  virtual double force() const = 0;
  // Largest opening, metres.
  virtual double max_width() const = 0;
};

}  // namespace kg
