from acrg_bullet.task.env import ObjectNavEnv
from acrg_bullet.task.evaluate import evaluate, oracle_policy, random_policy


def test_reference_policies_bracket_the_task(tiny_data):
    env = ObjectNavEnv("tiny", "test", observations=("detections",), data_dir=tiny_data)
    oracle = evaluate(env, oracle_policy).table()["all"]
    assert oracle["SR"] == 1.0 and oracle["SPL"] == 1.0 and oracle["n"] == 6
    rand = evaluate(env, random_policy(0)).table()["all"]
    assert rand["SR"] < 0.5 and rand["SPL"] <= rand["SR"]
    assert evaluate(env, random_policy(0)).table() == evaluate(env, random_policy(0)).table()  # deterministic
