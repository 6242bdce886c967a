"""The task: the Gymnasium env, episode metrics, the Agent interface and evaluation."""
