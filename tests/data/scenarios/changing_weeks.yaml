# A schedule that changes over the weeks: the lunch crowd at 12:00 for two weeks, then at 13:00; the
# delivery box on Tuesday and Thursday mornings for two weeks, then never; a spill on one Wednesday morning
# (calendar day 3 of a run that starts on a Monday); a daily crowd whose size varies by weekday.
name: changing_weeks
run: {start: {weekday: Mon, time: "08:00"}, days: 15}
world:
  walls:
    - [[0, 0], [10, 0]]
    - [[10, 0], [10, 8]]
    - [[10, 8], [0, 8]]
    - [[0, 8], [0, 0]]
  boxes:
    - name: delivery
      pose: [8.0, 5.5, 0]
      window: {weeks: [1, 2], days: [Tue, Thu], from: "08:00", to: "12:00"}
  hazards:
    - name: spill
      polygon: [[4.0, 1.0], [5.0, 1.0], [5.0, 2.0], [4.0, 2.0]]
      window: {first_day: 3, last_day: 3, from: "09:00", to: "11:00"}
  crowds:
    - name: lunch, early weeks
      route: [[1, 4], [9, 4]]
      window: {weeks: [1, 2], from: "12:00", to: "13:00"}
      per_minute: 20
    - name: lunch, later weeks
      route: [[1, 4], [9, 4]]
      window: {first_day: 11, from: "13:00", to: "14:00"}
      per_minute: 20
    - name: hallway
      route: [[1, 7], [9, 7]]
      window: {from: "08:00", to: "18:00"}
      per_minute: {Mon: 10, Tue: 30, Wed: 20, Thu: 30, Fri: 5}
robot:
  start: [0.5, 0.5, 0]
places: {dock: [0.5, 0.5, 0], far: [9.5, 7.5, 0]}
missions:
  errands:
    - {to: [far], at: ["10:00"]}
pictures: {vmaps: none, learning_curve: false}
