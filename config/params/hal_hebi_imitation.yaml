# HAL on HEBI's imitation group: HEBI's own stand-in for 16 modules (what is commanded comes back as
# feedback), through the same C API calls the real modules take. No robot, no network lookup.
hal:
  ros__parameters:
    bus: hebi
    hebi.imitation: true
    hebi.feedback_frequency: 200.0
    hebi.command_lifetime: 0.25
