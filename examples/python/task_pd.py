"""examples/cpp_controller/task_pd.cc in Python: a task-space PD with the desired wrench fed
forward and the nominal gravity compensated, registered as py_task_pd with its section py_task_pd
(docs/python.md)."""

import numpy as np

import mmbench

TASK_PD_DEFAULTS = {"kp": 300.0, "kd": 30.0, "kp_rot": 30.0, "kd_rot": 3.0,
                    "force_feedforward": True}


def rotation_vector(R):
    """angle * axis of the rotation matrix R."""
    cos = np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0)
    angle = np.arccos(cos)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    if angle < 1e-9:
        return 0.5 * w
    return angle / (2.0 * np.sin(angle)) * w


class TaskPd(mmbench.Controller):
    """examples/cpp_controller/task_pd.cc in Python:
    tau = G + J_hat^T (K (x_d - x) + D (x_dot_d - x_dot) + f_d), clipped to the torque limits."""

    seen_params = []  # every run's parameters, for the tests

    def configure(self, context):
        self.p = context.params
        self.limit = context.torque_limit
        TaskPd.seen_params.append(dict(context.params))

    def update(self, state, ref, model):
        p = self.p
        X = model.X_IT
        F = np.empty(6)
        F[:3] = p["kp"] * (ref.p - X[:3, 3]) + p["kd"] * (ref.V[:3] - model.x_dot[:3])
        F[3:] = (p["kp_rot"] * rotation_vector(ref.R @ X[:3, :3].T) +
                 p["kd_rot"] * (ref.V[3:] - model.x_dot[3:]))
        if p["force_feedforward"]:
            F += ref.f
        tau = model.J_hat.T @ F + model.G
        return np.clip(tau, -self.limit, self.limit)


def register(id="py_task_pd"):
    mmbench.register_controller(id, TaskPd, params=TASK_PD_DEFAULTS,
                                help="task-space PD in Python")
