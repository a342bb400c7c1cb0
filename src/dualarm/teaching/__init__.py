"""Teaching scaffolding: exercise self-checks, the equation map and the API page generator."""
