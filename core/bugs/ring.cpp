#include "bugs/ring.h"

namespace motionlab {

void markOutOfRing(BugWorld& world) {
    if (!world.ring) return;
    for (std::size_t i = 0; i < world.bodies.size(); ++i) {
        const BugBody& body = world.bodies[i];
        if (world.outStep[i] < 0 && outsideRing(*world.ring, body.x, body.y))
            world.outStep[i] = world.step;
    }
}

void updateMatch(BugWorld& world) {
    if (!world.ring || world.match.winner != MatchWinner::None) return;
    std::size_t sumo = 0, user = 0, sumoIn = 0, userIn = 0;
    for (std::size_t i = 0; i < world.bodies.size(); ++i) {
        const bool in = world.outStep[i] < 0;
        if (world.bodies[i].behavior == Behavior::Sumo) {
            ++sumo;
            sumoIn += in ? 1 : 0;
        } else {
            ++user;
            userIn += in ? 1 : 0;
        }
    }
    if (sumo == 0 || user == 0 || (sumoIn > 0 && userIn > 0)) return;
    world.match.winner = sumoIn > 0   ? MatchWinner::Sumo
                         : userIn > 0 ? MatchWinner::User
                                      : MatchWinner::Draw;
    world.match.endStep = world.step;
}

}  // namespace motionlab
