"""Private parameters -> the cores' config dataclasses (the only place that reads the parameter server)."""
import dataclasses

import rospy


def load_dataclass(cls, prefix="~", **nested):
    """cls(**values) from private parameters named like the fields; nested dataclasses from sub-namespaces."""
    kwargs = {}
    for f in dataclasses.fields(cls):
        if f.name in nested:
            kwargs[f.name] = load_dataclass(nested[f.name], prefix + f.name + "/")
            continue
        name = prefix + f.name
        if rospy.has_param(name):
            value = rospy.get_param(name)
            default = f.default if f.default is not dataclasses.MISSING else None
            if isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool):
                value = float(value)
            kwargs[f.name] = value
    return cls(**kwargs)
