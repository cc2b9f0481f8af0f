"""Microstructure: contact-network statistics, fabric and force anisotropies, stress eigen-analysis.

Public API: :mod:`~micromacro.micro.network` (:func:`select_contacts`,
:func:`rattlers`, :func:`coordination`, :func:`strong_weak`, :func:`force_pdf`,
:func:`contact_classes`), :mod:`~micromacro.micro.fabric` (:func:`fabric_tensor`,
:func:`force_tensors`, :func:`deviatoric_fabric`, :func:`anisotropy_tensor`,
:func:`anisotropy_histogram`, :func:`friction_estimates`) and
:mod:`~micromacro.micro.stress` (:func:`stress_analysis`, :func:`shear_rate`,
:func:`strain_rate_directions`, :func:`shear_plane_tilt`).
"""
from micromacro.micro.fabric import (Anisotropy, anisotropy_histogram, anisotropy_tensor, deviatoric_fabric,
                                     fabric_tensor, force_tensors, friction_estimates)
from micromacro.micro.network import (ContactClasses, Coordination, StrongWeak, contact_classes, coordination,
                                      force_pdf, rattlers, select_contacts, strong_weak)
from micromacro.micro.stress import (StressAnalysis, shear_plane_tilt, shear_rate, strain_rate_directions,
                                     stress_analysis)

__all__ = ["Anisotropy", "ContactClasses", "Coordination", "StressAnalysis", "StrongWeak", "anisotropy_histogram",
           "anisotropy_tensor", "contact_classes", "coordination", "deviatoric_fabric", "fabric_tensor",
           "force_pdf", "force_tensors", "friction_estimates", "rattlers", "select_contacts", "shear_plane_tilt",
           "shear_rate", "strain_rate_directions", "strong_weak", "stress_analysis"]
