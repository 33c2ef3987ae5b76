# The evaluation harness, one library per concept, built in the order of
# their dependencies: tracking <- queries <- suite <- report <- cli (docs/layout.md).
foreach(part tracking queries suite report cli)
  add_subdirectory(${part})
endforeach()
