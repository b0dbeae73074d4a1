#include "pdimpact/material/lamina.hpp"

namespace pdimpact {}  // namespace pdimpact
