# pitch::sim — the physics: field, robots, ball, referee, snapshots. The only module that sees Box2D.
add_library(pitch_sim
  ball.cpp
  box2d_timer.cpp
  field.cpp
  match.cpp
  match_state.cpp
  physics.cpp
  referee.cpp
  robot.cpp)
add_library(pitch::sim ALIAS pitch_sim)
target_include_directories(pitch_sim PUBLIC ${CMAKE_SOURCE_DIR})
# PRIVATE: users of pitch::sim never include <box2d/box2d.h> through its public headers.
target_link_libraries(pitch_sim PRIVATE box2d::box2d)
target_compile_features(pitch_sim PUBLIC cxx_std_20)
