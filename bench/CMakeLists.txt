# The Simbody model of the truck and its test sequence. Every file that sees Simbody
# headers includes bench/simbody.h (NDEBUG guard). Eigen-only code stays in files that
# never open the SimTK namespace (Simbody's catch-all operator!= breaks Eigen 3.4).
add_library(forkbench_bench
  mass_balance.cpp
  mass_properties.cpp
  mesh_mass_properties.cpp
  tmeasy_vertical.cpp
  vehicle_spec.cpp
  vehicle_spec_bodies.cpp
  vehicle_spec_force_laws.cpp
  vehicle_file.cpp
  contact_law.cpp
  lugre_friction.cpp
  tilting_mast.cpp
  tmeasy_longitudinal.cpp
  road_profile.cpp
  obstacle_section.cpp
  tyre_contact_force.cpp
  bushing.cpp
  drive_motion.cpp
  drive_torque.cpp
  brake_torque.cpp
  attachment_line.cpp
  held_cylinder.cpp
  held_cylinder_law.cpp
  valve_flow.cpp
  hydraulic_circuit.cpp
  step_interpolation.cpp
  mast_spec.cpp
  mast_lift_spec.cpp
  lift_chain.cpp
  end_stop.cpp
  guide_rollers.cpp
  roller_friction.cpp
  lifting_mast.cpp
  lift_loads.cpp
  rolling_start.cpp
  forklift_model.cpp
  coordinates.cpp
  static_equilibrium.cpp
  extensions/model_extension.cpp
  extensions/battery_rattle.cpp
  extensions/rear_backlash.cpp
  extensions/chassis_flex.cpp
  extensions/carriage_rebound.cpp
  extensions/tire_progressive.cpp
  extensions/cabin_mount_nonlinear.cpp
  extensions/obstacle_edge.cpp
  extensions/tyre_liftoff.cpp
  modal_linearisation.cpp
  modal_eigen.cpp
  interface_loads.cpp
  accelerometers.cpp
  run_integration.cpp
  run_start.cpp
  record_sampler.cpp
  bump_test.cpp
  braking_test.cpp
  lift_cycle_test.cpp
  payload.cpp
)
target_include_directories(forkbench_bench PUBLIC ${PROJECT_SOURCE_DIR} ${Simbody_INCLUDE_DIR})
target_link_libraries(forkbench_bench PUBLIC forkbench_loads forkbench_common ${Simbody_LIBRARIES} Eigen3::Eigen)
target_link_libraries(forkbench_bench PRIVATE assimp::assimp)
