"""Pure numerics on arrays and tables: scene similarity (paper Sec. V), complexity and statistics."""
