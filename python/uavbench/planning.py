"""The registered planners and one planning run, as ``uavbench planners`` and ``uavbench plan`` give them.

The GIL is released while a planner plans, so threads can plan side by side.
"""

from . import _arguments, _core


def planners(settings=False):
    """The planners' names; with settings=True, {name: {"summary", "settings": {key: (value, range, help)}}}."""
    table = _core.planner_table()
    if not settings:
        return [name for name, _, _ in table]
    return {name: {"summary": summary, "settings": {key: (value, valid, help_text) for key, value, valid, help_text in entries}}
            for name, summary, entries in table}


def plan(name, scene, time_limit=10.0, seed=0, **settings):
    """One planning run of planner `name` on `scene` (a name, a YAML file or a Scene).

    Settings are the planner's (``planners(settings=True)``), given as keyword
    arguments in the spelling of ``--set key=value``. Returns a PlanResult:
    status ("exact", "approximate", "timeout", "invalid_problem"), path,
    planning_time_s, time_to_first_solution_s, statistics, message, settings.
    """
    scene = _arguments.scene_argument(scene)
    seed = _arguments.seed_argument(seed)
    assignments = [(key, _arguments.setting_text(value)) for key, value in settings.items()]
    return _core.plan(name, scene, float(time_limit), seed, assignments)
