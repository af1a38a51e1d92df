"""Shared-parameter PPO on TorchRL (the ``ppo`` extra): the second baseline family beside ES."""
