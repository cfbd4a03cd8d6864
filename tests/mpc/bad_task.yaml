task: broken
terms:
  - name: right_hand
    type: site_position
    site: right_hand
    weight: lots
    target: [0.3, -0.3, 0.8]
