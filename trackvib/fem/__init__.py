r"""Finite elements in the moving frame (Section 2.2 of the paper).

==================  ================================================================================
``elements``        Hermite cubic element matrices, Eqs. (37)-(41)
``assembly``        mesh, sparse assembly, the vehicle DOF and gravity load (Eq. 39)
``boundary``        transparent boundaries: exact dynamic stiffness and its narrow-band localisation
``discretisation``  the discretisation policy of every solver: element length, domain, time step
``periodic``        frequency-domain solutions: quasi-static, first order, harmonic balance
``newmark``         Newmark integration with the paper's discretisation rules and stationarity test
==================  ================================================================================
"""
from .assembly import FEModel, Mesh, assemble, make_mesh
from .boundary import dynamic_stiffness, localised_boundary, reflection_matrix
from .discretisation import default_domain, rules
from .elements import element_matrices
from .newmark import StationarityError, integrate, newmark_model
from .periodic import first_order, harmonic_balance, quasi_static

__all__ = ["FEModel", "Mesh", "assemble", "default_domain", "make_mesh", "dynamic_stiffness",
           "localised_boundary", "reflection_matrix", "element_matrices", "StationarityError",
           "integrate", "newmark_model", "rules", "first_order", "harmonic_balance", "quasi_static"]
