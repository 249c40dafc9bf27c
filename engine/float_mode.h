// The floating-point mode episodes run in.
#pragma once

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace ruda {

// flushes subnormal numbers to zero (FTZ and DAZ) on this thread while in scope. a robot at rest
// lets velocities decay into subnormals, which x86 computes about 1.5x slower (measured on the
// standing hexapod); zero instead changes nothing physical. every episode runs under it, on any
// thread, so results do not depend on which thread ran them
class FlushSubnormals {
 public:
#if defined(__SSE__)
  FlushSubnormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | kFtzDaz); }
  ~FlushSubnormals() { _mm_setcsr(saved_); }

 private:
  static constexpr unsigned kFtzDaz =
      0x8040;  // MXCSR flush-to-zero (bit 15), denormals-are-zero (bit 6)
  unsigned saved_;
#endif
};

}  // namespace ruda
