// Linked with every object of one of io, planning, render and eval and that module's own dependencies only
// (tests/CMakeLists.txt): the link fails if the module calls into groundhog::sim, Box2D, or anything else
// it does not declare.
int main() { return 0; }
