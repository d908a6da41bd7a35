# A railway line for 'strainwatch run --line' and the Slurm scripts beside this file
# (README, "A whole line on Slurm"): one configuration file per bridge, relative to
# this file, and the inbox subfolder where the monitoring system drops its records
# (leave 'inbox' out when a bridge's records arrive in the inbox itself).
line:
  name: example-line
  bridges:
    - {config: ../two-span-bridge.yaml, inbox: example-viaduct}
    - {config: bridges/dk1203-viaduct.yaml, inbox: dk1203-viaduct}
    - {config: bridges/dk1217-viaduct.yaml, inbox: dk1217-viaduct}
