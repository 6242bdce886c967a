"""The room generator: plan, recipes, per-type recipes, generation with physics settling, checks, parallel build."""
