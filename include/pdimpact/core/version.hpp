#pragma once
// The code's version: the project version and the git commit it was built from
// (cmake/WriteVersion.cmake), for `pdimpact --version` and every output's provenance.

namespace pdimpact {

const char* version();

}  // namespace pdimpact
