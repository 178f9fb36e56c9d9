// One input pin, read by level. Boards hand the application those that are optional wiring
// (the BMP085's EOC output) as a pointer that is null where the pin is not connected.
#pragma once

namespace wimu::bsp {

class DigitalInput {
 public:
  [[nodiscard]] virtual bool high() const = 0;

 protected:
  DigitalInput() = default;
  ~DigitalInput() = default;
  DigitalInput(const DigitalInput&) = default;
  DigitalInput& operator=(const DigitalInput&) = default;
};

}  // namespace wimu::bsp
