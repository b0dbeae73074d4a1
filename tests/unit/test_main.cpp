// GoogleTest entry: MPI (Teuchos) and Kokkos live for the whole test program.
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <Teuchos_GlobalMPISession.hpp>
#include <cstring>

int main(int argc, char* argv[]) {
  Teuchos::GlobalMPISession mpi(&argc, &argv, nullptr);
  bool listing = false;  // CMake's test discovery: list names only, without Kokkos' messages
  for (int a = 1; a < argc; ++a) listing = listing || !std::strcmp(argv[a], "--gtest_list_tests");
  ::testing::InitGoogleTest(&argc, argv);
  if (listing) return RUN_ALL_TESTS();
  Kokkos::ScopeGuard kokkos(argc, argv);
  return RUN_ALL_TESTS();
}
