# The simulated hardware behind runtime/hardware's interfaces: the Xtion
# depth camera, the MuJoCo world with the KUKA LWR 4 and the WSG 50, scenes,
# and episodes of the runtime pipeline run against them. One library per
# subfolder; the runtime includes none of it.
kg_add_subdirectories()
