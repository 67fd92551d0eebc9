"""What Tangy learns from demonstrations: the (state, behavior) pairs, their store, the random
forest that turns them into a probabilistic policy, and how a policy is inspected and kept."""
