# Hand-written paraphrases of UA-Net-mini's text motion classes: an evaluation set only.
#
# Written by hand, not from the dataset's phrase templates (plugins/dataset_ua_net_mini/
# uniact_ua_net_mini/text_motions.py): synonyms ("palm", "fist", "trunk", "thigh", "heel"), other
# word orders ("with the right hand, ..."), purpose clauses ("use your right hand to ..."),
# articles instead of possessives. Nothing reads this file for training: `uniact train` takes
# texts from the dataset only; tests/test_paraphrases.py checks that no entry is a template text.
#
# Labels: verb = the dataset motion class (a UA-Net-mini verb); side = left | right | both | none
# (the limb the instruction names; none: not said); part = arm | leg | torso, the body part that
# must visibly move (uniact eval generation --held-out paraphrases checks it kinematically).
version: 1
instructions:
  # -- arm gestures
  - {text: "lift your left arm and wave it", verb: wave, side: left, part: arm}
  - {text: "use your right hand to wave hello", verb: wave, side: right, part: arm}
  - {text: "greet someone by waving the left palm", verb: wave, side: left, part: arm}
  - {text: "give a friendly wave using the right arm", verb: wave, side: right, part: arm}
  - {text: "hold both hands up high and wave them about", verb: wave, side: both, part: arm}
  - {text: "say hi with a wave of the left hand", verb: wave, side: left, part: arm}
  - {text: "with the right hand, wave at the crowd", verb: wave, side: right, part: arm}
  - {text: "bid farewell with the left hand", verb: wave goodbye, side: left, part: arm}
  - {text: "wave bye-bye using your right palm", verb: wave goodbye, side: right, part: arm}
  - {text: "applaud", verb: clap, side: both, part: arm}
  - {text: "bring your palms together again and again", verb: clap, side: both, part: arm}
  - {text: "put your hands together for the performers", verb: clap, side: both, part: arm}
  - {text: "applaud with your hands high above your head", verb: clap overhead, side: both, part: arm}
  - {text: "extend your left index finger straight ahead", verb: point, side: left, part: arm}
  - {text: "with your right arm, show me something in front of you", verb: point, side: right, part: arm}
  - {text: "aim your left finger at the ceiling", verb: point up, side: left, part: arm}
  - {text: "indicate the sky using the right index finger", verb: point up, side: right, part: arm}
  - {text: "stick your left arm out and show something off to that side", verb: point sideways, side: left, part: arm}
  - {text: "show the way to your right with the right arm held out", verb: point sideways, side: right, part: arm}
  - {text: "bring your right hand to your brow like a soldier", verb: salute, side: right, part: arm}
  - {text: "salute the flag using the left hand", verb: salute, side: left, part: arm}
  - {text: "hold both arms high over your head", verb: raise arms, side: both, part: arm}
  - {text: "lift the left arm toward the ceiling", verb: raise hand, side: left, part: arm}
  - {text: "get your right arm up high", verb: raise hand, side: right, part: arm}
  - {text: "arms up, both of them", verb: raise arms, side: both, part: arm}
  - {text: "put the right hand in the air like a student with a question", verb: raise hand, side: right, part: arm}
  - {text: "hold up the left hand to ask something", verb: raise hand, side: left, part: arm}
  - {text: "open your arms wide to either side", verb: stretch arms, side: both, part: arm}
  - {text: "extend the left arm out away from your body", verb: stretch arms, side: left, part: arm}
  - {text: "reach your right arm straight out to the side", verb: stretch arms, side: right, part: arm}
  - {text: "reach both hands high toward the sky", verb: stretch up, side: both, part: arm}
  - {text: "move your arms up and down like a flying bird", verb: flap arms, side: both, part: arm}
  - {text: "pretend to be a chicken flapping its wings", verb: flap arms, side: both, part: arm}
  - {text: "jab forward with the left fist", verb: punch, side: left, part: arm}
  - {text: "strike straight ahead with your right fist", verb: punch, side: right, part: arm}
  - {text: "throw an upward punch with the left fist", verb: uppercut, side: left, part: arm}
  - {text: "drive your right fist up toward an opponent's chin", verb: uppercut, side: right, part: arm}
  - {text: "circle the right arm around and around", verb: arm circles, side: right, part: arm}
  - {text: "draw big loops in the air with both arms", verb: arm circles, side: both, part: arm}
  - {text: "spin your left arm in loops", verb: arm circles, side: left, part: arm}
  - {text: "greet a friend with a handshake using the right hand", verb: shake hands, side: right, part: arm}
  - {text: "motion with your left hand for someone to approach", verb: beckon, side: left, part: arm}
  - {text: "call a person over with a curling motion of the right hand", verb: beckon, side: right, part: arm}
  - {text: "show approval with your right thumb", verb: thumbs up, side: right, part: arm}
  - {text: "stick up the left thumb to say well done", verb: thumbs up, side: left, part: arm}
  - {text: "wrap your arms across your body and hold them there", verb: cross arms, side: both, part: arm}
  - {text: "rest your fists on your waist", verb: hands on hips, side: both, part: arm}
  - {text: "do the freestyle stroke with your arms", verb: swim, side: both, part: arm}
  - {text: "shove something away from you with both palms", verb: push, side: both, part: arm}
  - {text: "haul a heavy rope in with both hands", verb: pull, side: both, part: arm}
  - {text: "lead a symphony with your arms", verb: conduct, side: both, part: arm}
  - {text: "lift your shoulders up toward your ears", verb: shrug, side: both, part: arm}
  - {text: "wrap both arms around someone", verb: hug, side: both, part: arm}
  - {text: "tap away at a computer keyboard", verb: type, side: both, part: arm}
  - {text: "scrub your hands together under the tap", verb: wash hands, side: both, part: arm}
  - {text: "hold a big package in front of your chest", verb: carry box, side: both, part: arm}
  - {text: "press your palms together in front of your chest", verb: pray, side: both, part: arm}
  - {text: "stand with your arms straight out like the letter T", verb: t pose, side: both, part: arm}
  - {text: "throw a flurry of punches at an imaginary opponent", verb: box, side: both, part: arm}
  - {text: "pull oars through the water", verb: row, side: both, part: arm}
  - {text: "shuffle like the undead with your arms stretched forward", verb: zombie walk, side: both, part: arm}
  # -- legs
  - {text: "kick the ball with your left foot", verb: kick, side: left, part: leg}
  - {text: "boot an imaginary ball with the right foot", verb: kick, side: right, part: leg}
  - {text: "swing the left foot forward in a kick", verb: kick, side: left, part: leg}
  - {text: "give a kick using the right foot", verb: kick, side: right, part: leg}
  - {text: "bring the right knee up toward your chest", verb: knee raise, side: right, part: leg}
  - {text: "lift the left thigh until the knee points forward", verb: knee raise, side: left, part: leg}
  - {text: "take a big step in place with each foot in turn", verb: march, side: none, part: leg}
  - {text: "stamp the ground hard with the left foot", verb: stomp, side: left, part: leg}
  - {text: "bring your right heel down hard on the floor", verb: stomp, side: right, part: leg}
  - {text: "swing the left leg forward and backward like a pendulum", verb: leg swing, side: left, part: leg}
  - {text: "let your right leg swing to and fro", verb: leg swing, side: right, part: leg}
  - {text: "move the right leg outward, away from your body", verb: side leg raise, side: right, part: leg}
  - {text: "open your left leg out sideways and bring it back", verb: side leg raise, side: left, part: leg}
  - {text: "step in place lifting your knees", verb: march, side: none, part: leg}
  - {text: "walk on the spot like a soldier", verb: march, side: none, part: leg}
  - {text: "do a light jog without going anywhere", verb: jog in place, side: none, part: leg}
  - {text: "run in place bringing your knees up to your waist", verb: high knees, side: none, part: leg}
  - {text: "shuffle your feet left and right", verb: step side to side, side: none, part: leg}
  - {text: "lift your heels off the floor and lower them again", verb: heel raise, side: both, part: leg}
  - {text: "stand up on the balls of your feet", verb: tip toe, side: both, part: leg}
  - {text: "step forward into a lunge with the right foot", verb: lunge, side: right, part: leg}
  - {text: "drop into a lunge, left foot in front", verb: lunge, side: left, part: leg}
  - {text: "bend your knees and lower your hips, then stand back up", verb: squat, side: both, part: leg}
  - {text: "sit down into an invisible chair", verb: squat, side: both, part: leg}
  - {text: "lower yourself into a squat slowly", verb: squat, side: both, part: leg}
  - {text: "sink all the way down until your thighs are below your knees", verb: deep squat, side: both, part: leg}
  - {text: "dip a little by flexing your knees", verb: half squat, side: both, part: leg}
  - {text: "duck down low and stay small", verb: crouch, side: both, part: leg}
  - {text: "bob your body up and down on springy knees", verb: bounce, side: both, part: leg}
  # -- torso
  - {text: "bow to the audience", verb: bow, side: none, part: torso}
  - {text: "give a respectful bow from the hips", verb: bow, side: none, part: torso}
  - {text: "lower your head and chest in greeting", verb: bow, side: none, part: torso}
  - {text: "dip your chest forward a few times as if saying yes", verb: nod, side: none, part: torso}
  - {text: "tilt your trunk toward the left", verb: lean, side: left, part: torso}
  - {text: "lean over to your right side", verb: lean, side: right, part: torso}
  - {text: "tip your chest forward", verb: lean forward, side: none, part: torso}
  - {text: "move your shoulders backward and arch", verb: lean back, side: none, part: torso}
  - {text: "rotate your chest toward the left", verb: twist torso, side: left, part: torso}
  - {text: "turn your shoulders to the right while your hips stay still", verb: twist torso, side: right, part: torso}
  - {text: "stretch sideways to the left with the opposite arm overhead", verb: side bend, side: left, part: torso}
  - {text: "fold forward and reach for your feet", verb: touch toes, side: none, part: torso}
  - {text: "swivel your trunk one way then the other as if scanning the room", verb: look around, side: none, part: torso}
  - {text: "rock your hips and chest gently side to side", verb: sway, side: none, part: torso}
  - {text: "circle your hips like a hula dancer", verb: hula, side: none, part: torso}
  # -- sports and daily actions
  - {text: "toss a ball overhand using the right arm", verb: throw, side: right, part: arm}
  - {text: "pitch a baseball with your left hand", verb: throw, side: left, part: arm}
  - {text: "bounce a basketball on the floor with the left hand", verb: dribble, side: left, part: arm}
  - {text: "curl a dumbbell with the right arm", verb: lift weights, side: right, part: arm}
  - {text: "do biceps curls with both arms", verb: lift weights, side: both, part: arm}
  - {text: "raise a glass to your lips with your left hand and sip", verb: drink, side: left, part: arm}
  - {text: "have a sip from a mug held in the right hand", verb: drink, side: right, part: arm}
  - {text: "hold a phone against your left ear", verb: phone call, side: left, part: arm}
  - {text: "scrub your teeth with a toothbrush in the right hand", verb: brush teeth, side: right, part: arm}
  - {text: "run a comb through your hair using the left hand", verb: comb hair, side: left, part: arm}
  - {text: "rap your knuckles on a door with the right hand", verb: knock, side: right, part: arm}
  - {text: "mix soup in a pot using your left hand", verb: stir, side: left, part: arm}
  - {text: "clean the tabletop with a cloth in your right hand", verb: wipe table, side: right, part: arm}
  - {text: "spoon some food into your mouth with the left hand", verb: eat, side: left, part: arm}
  - {text: "turn a door handle and pull with your right hand", verb: open door, side: right, part: arm}
  - {text: "rub the top of your head with your left fingers", verb: scratch head, side: left, part: arm}
  - {text: "bang a nail in using the right hand", verb: hammer, side: right, part: arm}
  - {text: "glance at the watch on your left wrist", verb: look at watch, side: left, part: arm}
  - {text: "punch the air in triumph with your right fist", verb: fist pump, side: right, part: arm}
  - {text: "kiss your left palm and send it off toward someone", verb: blow a kiss, side: left, part: arm}
  - {text: "smack your forehead with your right palm", verb: facepalm, side: right, part: arm}
  - {text: "throw your left arm up and cheer", verb: cheer, side: left, part: arm}
  - {text: "hooray, both fists in the air", verb: cheer, side: both, part: arm}
  - {text: "toss a tennis ball up and hit it over your head with the right hand", verb: serve a tennis ball, side: none, part: arm}
  - {text: "return the ball with a right-handed forehand", verb: forehand, side: right, part: arm}
  - {text: "stroke a canoe paddle through the water on your left side", verb: paddle, side: none, part: arm}
  - {text: "drive a golf ball down the fairway", verb: golf swing, side: none, part: arm}
  - {text: "push a broom across the floor", verb: sweep, side: none, part: arm}
  - {text: "launch a basketball toward the hoop", verb: shoot a basketball, side: both, part: arm}
  - {text: "pretend to strum a guitar", verb: air guitar, side: none, part: arm}
