"""Write the paper's six scenarios (S1-S6) and the 100-obstacle case as problem files beside this script.

Usage: ``python scenarios/paper/generate.py [--seed 0]``. Layouts: ``adrrt_sumo.obstacles.synthetic``
(100 m x 100 m map, start (5, 5), goal (95, 95), rotated square-ish obstacles of 2-6 m side, 2-4 m in the
sparse S2/S3, robot radius 0.5 m; clusters along the start-goal diagonal as the paper describes).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))

from adrrt_sumo.obstacles.synthetic import PAPER_SCENARIOS, paper_scenario  # noqa: E402
from adrrt_sumo.planning_problem import save_problem  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    for name in PAPER_SCENARIOS:
        path = HERE / f"{name}.json"
        save_problem(paper_scenario(name, args.seed), path)
        print(path.relative_to(HERE.parents[1]))


if __name__ == "__main__":
    main()
