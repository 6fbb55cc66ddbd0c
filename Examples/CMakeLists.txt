# Runnable C++ pipelines; the Python ones (Examples/Python) need no build.
find_package(VTK 9.1 REQUIRED COMPONENTS FiltersCore FiltersSources IOXML)

add_executable(PhantomCheck Cxx/PhantomCheck.cxx)
target_link_libraries(PhantomCheck PRIVATE VirtualIntervention::Filters VTK::IOXML)
vi_target_warnings(PhantomCheck)

add_executable(StentGraft Cxx/StentGraft.cxx)
target_link_libraries(StentGraft PRIVATE VirtualIntervention::Filters VTK::IOXML)
vi_target_warnings(StentGraft)

add_executable(BifurcatedStentGraft Cxx/BifurcatedStentGraft.cxx)
target_link_libraries(BifurcatedStentGraft PRIVATE VirtualIntervention::Filters VTK::IOXML)
vi_target_warnings(BifurcatedStentGraft)

add_executable(SideBranchStent Cxx/SideBranchStent.cxx)
target_link_libraries(SideBranchStent PRIVATE VirtualIntervention::Filters VTK::IOXML)
vi_target_warnings(SideBranchStent)

add_executable(JoinBranch Cxx/JoinBranch.cxx)
target_link_libraries(JoinBranch PRIVATE VirtualIntervention::Filters VTK::FiltersCore VTK::FiltersSources VTK::IOXML)
vi_target_warnings(JoinBranch)

add_executable(BypassGraft Cxx/BypassGraft.cxx)
target_link_libraries(BypassGraft PRIVATE VirtualIntervention::Filters VTK::IOXML)
vi_target_warnings(BypassGraft)

add_executable(StrutPattern Cxx/StrutPattern.cxx)
target_link_libraries(StrutPattern PRIVATE VirtualIntervention::Filters VTK::IOXML)
vi_target_warnings(StrutPattern)
