"""Teaching scaffolding: exercise self-checks, the tables and the equation map."""
