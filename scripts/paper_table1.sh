# Table 1 of the paper (Iikawa & Katsuragi 2025): per granular type, the
# grain friction mu_gg, the rolling shape parameter chi and the angle of
# repose phi [deg] its sand piles gave. Sourced by the scripts that run
# the paper's types (scripts/run_*.sh); scripts/repose_table_summary.py
# reads phi from here. The C++ home of the same table is msgs/paper.
declare -A mu=([A]=0.1 [B]=0.2 [C]=0.8 [D]=1.0)
declare -A chi=([A]=0.05 [B]=0.2 [C]=0.6 [D]=1.0)
declare -A phi=([A]=17.3 [B]=25.0 [C]=35.6 [D]=38.6)
