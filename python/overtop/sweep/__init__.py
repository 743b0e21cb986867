"""Campaigns: many cases from one base case, run on a local Dask cluster or any Dask scheduler.

>>> from overtop.sweep import load_campaign, run_campaign
>>> campaign = load_campaign("cases/campaigns/tank_dp/campaign.toml")   # doctest: +SKIP
>>> result = run_campaign(campaign)                                      # doctest: +SKIP
>>> result.table                       # runs/tank_dp/campaign.csv        doctest: +SKIP

The file format, the directory layout, resuming and cluster setups are described in
docs/campaigns.md. ``overtop sweep campaign.toml`` is the command-line door.
"""

from overtop.sweep.campaign import (
    Campaign,
    CampaignError,
    CaseSpec,
    case_hash,
    get_path,
    load_campaign,
    set_path,
)
from overtop.sweep.progress import CampaignProgress, ProgressBar
from overtop.sweep.runner import (
    CampaignResult,
    CaseTask,
    default_code_version,
    execute_case,
    local_workers,
    run_campaign,
    simulate_case,
)
from overtop.sweep.store import CampaignBusyError, CampaignStore

__all__ = [
    "Campaign",
    "CampaignBusyError",
    "CampaignError",
    "CampaignProgress",
    "CampaignResult",
    "CampaignStore",
    "CaseSpec",
    "CaseTask",
    "ProgressBar",
    "case_hash",
    "default_code_version",
    "execute_case",
    "get_path",
    "load_campaign",
    "local_workers",
    "run_campaign",
    "set_path",
    "simulate_case",
]
