// GoogleTest entry: MPI (Teuchos) and Kokkos live for the whole test program.
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <Teuchos_GlobalMPISession.hpp>

int main(int argc, char* argv[]) {
  Teuchos::GlobalMPISession mpi(&argc, &argv, nullptr);
  ::testing::InitGoogleTest(&argc, argv);
  Kokkos::ScopeGuard kokkos(argc, argv);
  return RUN_ALL_TESTS();
}
