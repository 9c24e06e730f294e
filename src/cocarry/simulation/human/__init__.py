"""Simulated human partners: swappable models behind PartnerModel."""

from cocarry.scene.human_parameters import HumanParameters
from cocarry.scene.intention_script import IntentionScript
from cocarry.scene.intention_segment import IntentionSegment
from cocarry.simulation.human.impedance_human import ImpedanceHuman
from cocarry.simulation.human.partner_model import GraspState, PartnerModel
from cocarry.simulation.human.partner_population import PartnerPopulation

__all__ = [
    "GraspState",
    "HumanParameters",
    "ImpedanceHuman",
    "IntentionScript",
    "IntentionSegment",
    "PartnerModel",
    "PartnerPopulation",
]
