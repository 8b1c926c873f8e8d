"""JuPedSim 1.4.2 SocialForceModel on the paper's crowd scenario (Section 3.1),
set up as docs/design-readings.md ("The crowd engine's peer: JuPedSim") says:
B x (600 m starting area + 60 m deck), 10*rho*B*L agents placed with a minimum
spacing of 0.6 m and 0.35 m from the walls, desired speeds N(1.35, 0.25)
truncated to [0.65, 2.05], dt 0.01 s, a direct-steering stage whose target is
reset every 0.2 s to (x_end + 1, own y), agents removed once past the deck end,
the polygon 2 m longer than the deck. Prints simulated agent-seconds per
CPU-second (one core) for a fixed simulated duration.

usage: python jupedsim_corridor.py WIDTH RHO [SIMULATED_SECONDS]
"""
import random
import sys
import time

import jupedsim as jps

L, START = 60.0, 600.0


def main():
    width, rho = float(sys.argv[1]), float(sys.argv[2])
    duration = float(sys.argv[3]) if len(sys.argv) > 3 else 60.0
    rng = random.Random(1)
    n = round(10 * rho * width * L)
    polygon = [(-START, 0.0), (L + 2.0, 0.0), (L + 2.0, width), (-START, width)]
    sim = jps.Simulation(model=jps.SocialForceModel(), geometry=polygon, dt=0.01)
    stage = sim.add_direct_steering_stage()
    journey = sim.add_journey(jps.JourneyDescription([stage]))
    cell, placed = 0.6, {}
    count = 0
    while count < n:
        x, y = rng.uniform(-START + 0.35, -0.35), rng.uniform(0.35, width - 0.35)
        cx, cy = int(x // cell), int(y // cell)
        if any((px - x) ** 2 + (py - y) ** 2 < 0.36
               for i in (-1, 0, 1) for j in (-1, 0, 1)
               for px, py in placed.get((cx + i, cy + j), [])):
            continue
        placed.setdefault((cx, cy), []).append((x, y))
        v0 = -1.0
        while not 0.65 <= v0 <= 2.05:
            v0 = rng.gauss(1.35, 0.25)
        sim.add_agent(jps.SocialForceModelAgentParameters(
            position=(x, y), orientation=(1.0, 0.0), journey_id=journey, stage_id=stage,
            desired_speed=v0, radius=0.25))
        count += 1
    agent_seconds, steps = 0.0, round(duration / 0.01)
    cpu0 = time.process_time()
    for k in range(steps):
        if k % 20 == 0:
            for agent in sim.agents():
                x, y = agent.position
                if x > L:
                    sim.mark_agent_for_removal(agent.id)
                else:
                    agent.target = (L + 1.0, y)
        agent_seconds += sim.agent_count() * 0.01
        sim.iterate()
    cpu = time.process_time() - cpu0
    print(f"jupedsim SocialForceModel B {width} rho {rho}: {n} agents, {agent_seconds:.0f} agent-s "
          f"in {cpu:.1f} CPU-s = {agent_seconds / cpu:.0f} agent-s per CPU-s")


if __name__ == "__main__":
    main()
