"""cmdp: near-optimal, contact-leveraging manipulation plans under action uncertainty.

The C++ library's scenes, simulator, planners, plan files and executor (docs/python.md):

    import cmdp
    scene = cmdp.Scene("peg_in_hole")            # a built-in scene, a YAML file, or Scene.from_yaml(text)
    plan = cmdp.plan(scene, "composite")          # the parameters of `cmdp plan` by name: samples=..., ...
    plan.save("plan.h5")                          # or cmdp.Plan.load("plan.h5")
    print(plan.evaluate(trials=500)["evaluation"])  # the dictionary `cmdp evaluate --json` prints
    controller = cmdp.Controller(plan)            # a robot's loop: controller.act(pose) -> twist

Errors in what is given (a bad scene, a bad parameter, a file that is not a plan) raise ValueError
with the CLI's message (FILE:LINE: error: ...). A plan without a way into the goal warns with
cmdp.PlanWarning (the CLI's "cmdp: warning: ..." text) and lists it in plan.warnings.
"""

from ._cmdp import (  # noqa: F401
    Controller,
    Interrupted,
    Plan,
    PlanWarning,
    Scene,
    Simulator,
    TrialNoise,
    builtin_scenes,
    viewer_built,
    plan,
    resume,
)

__all__ = [
    "Controller",
    "Interrupted",
    "Plan",
    "PlanWarning",
    "Scene",
    "Simulator",
    "TrialNoise",
    "builtin_scenes",
    "viewer_built",
    "plan",
    "resume",
]
