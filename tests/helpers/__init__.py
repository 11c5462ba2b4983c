"""Code the tests share: reference implementations, strategies, paths. Test modules import
from here, never from one another."""
