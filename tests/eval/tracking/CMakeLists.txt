uavbench_add_test(uavbench_tracking_tests
  SOURCES
    rotor_allocation_test.cpp
    hexarotor_model_test.cpp
    second_order_jet_test.cpp
    quintic_spline_test.cpp
    path_reference_test.cpp
    backstepping_controller_test.cpp
    path_tracker_test.cpp
    vehicle_file_test.cpp
  LIBS uavbench_tracking)
